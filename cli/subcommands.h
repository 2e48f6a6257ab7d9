#pragma once
// Entry points of the subcommands; commands.cpp lists them in one table.
#include "command.h"
#include "json_io.h"
#include "screwmesh/geom/input_error.h"

namespace screwmesh::cli {

// screwmesh screw: input {"transform"} or {"from", "to"}; output a displacement.
json compute_screw(const json& in);
int run_screw(const Invocation& inv);

}  // namespace screwmesh::cli
