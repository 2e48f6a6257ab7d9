#pragma once
// Model: what the geometry stage of a job computes from the spec's task — the numbers of the
// report and the solids to export and draw.
#include <vector>

#include "json_io.h"
#include "run_spec.h"
#include "screwmesh/geom/triangle_mesh.h"

namespace screwmesh::cli {

struct Model {
  json report;                    // the exact numbers (report.json)
  std::vector<geom::Part> parts;  // the solids, in millimetres
};

// The geometry stage: task → numbers and solids. Throws InputError for a bad task.
Model build_model(const RunSpec& spec);

}  // namespace screwmesh::cli
