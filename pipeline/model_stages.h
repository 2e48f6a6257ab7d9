#pragma once
// Internal: the geometry stages of build_model, one a task kind.
#include "screwmesh/pipeline/build_model.h"

namespace screwmesh::pipeline {

// The cylindroid tasks: the finite screw cylindroid of a line displacement, and the cylindroid
// of two screws.
Model line_displacement_model(const LineDisplacementTask& t, const ModelOptions& options);
Model screws_model(const ScrewsTask& t, const ModelOptions& options);
// The three-position tasks: synthesis, then the Bennett linkage with its cylindroid, tetrahedron
// and link parts (synthesis_model.cpp).
Model synthesis_model(const geom::RRSynthesis& syn, const ModelOptions& options);

}  // namespace screwmesh::pipeline
