#pragma once
// Internal: the size of a job's model, and the limits that keep its meshes bounded.
#include "screwmesh/pipeline/build_model.h"

namespace screwmesh::pipeline {

// The scale (mm per input unit) that makes a model of the given extent (input units) about
// 120 mm across, unless the options set scale_mm. Throws core::InputError (scale_mm,
// chordal_error_mm, thickness_mm, clearance_mm) when the model at that scale is beyond the
// limits of docs/spec.md.
double model_scale(const ModelOptions& options, double extent);

// The cylindroid of c's two screws with every length and pitch multiplied by k (to millimetres).
geom::TwoScrewCylindroid scaled_cylindroid(const geom::TwoScrewCylindroid& c, double k);

}  // namespace screwmesh::pipeline
