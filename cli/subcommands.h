#pragma once
// Entry points of the subcommands; commands.cpp lists them in one table.
#include "command.h"
#include "json_io.h"
#include "screwmesh/geom/input_error.h"

namespace screwmesh::cli {

// screwmesh screw: input {"transform"} or {"from", "to"}; output a displacement.
json compute_screw(const json& in);
int run_screw(const Invocation& inv);

// screwmesh run [SPEC...] --out DIR [--jobs N]: the main job; with no SPEC, samples/default.json.
int run_run(const Invocation& inv);
// The default spec: samples/default.json of the source tree the executable was built from.
std::string default_spec_path();
// screwmesh cylindroid: dispatches on the input form (cmd_cylindroid.cpp).
json compute_cylindroid(const json& in);
int run_cylindroid(const Invocation& inv);
// The {"line_displacement": {g1, v1, g2, v2}} form: the finite screw cylindroid (Ramahi-Tokad);
// optional "alphas": [deg…] or "samples": N generators.
json compute_cylindroid_of_line_displacement(const json& in);

// screwmesh check FILE...: {"files": [{path, triangles, closed, manifold, outward,
// self_intersecting, volume, valid, …}]}; exit 0 when all are valid, 3 otherwise, 2 when a file
// cannot be read (nothing is printed then).
int run_check(const Invocation& inv);

}  // namespace screwmesh::cli
