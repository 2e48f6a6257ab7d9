#pragma once
// The `check` subcommand's JSON (docs/cli.md): each mesh's validity and, asked for, printability.
#include <string>
#include <vector>

#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/mesh/print_analysis.h"
#include "screwmesh/spec/json_io.h"

namespace screwmesh::spec {

// check's "files" entries for meshes read from paths (named as given): {path, triangles, closed,
// manifold, outward, self_intersecting, volume (mm³), valid, …}, each with "print" (areas in mm²,
// mesh::analyze_print) when print is set.
// The printability findings of one part (areas in mm², floating islands), as check --print and
// report.json's "print" and "kit" give them.
json part_print_json(const mesh::PartPrintability& p);

json check_json(const std::vector<core::TriangleMesh>& meshes, const std::vector<std::string>& paths, bool print);

}  // namespace screwmesh::spec
