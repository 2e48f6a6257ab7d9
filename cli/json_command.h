#pragma once
// A subcommand that maps one JSON input (file or "-") to one JSON document on standard output.
#include "command.h"
#include "json_io.h"

namespace screwmesh::cli {

// Reads inv.inputs[0], calls compute, prints the result; exceptions propagate to main.
int run_json_command(const Invocation& inv, json (*compute)(const json& input));

}  // namespace screwmesh::cli
