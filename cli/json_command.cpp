// The subcommands that map one JSON input (file or "-") to one JSON document on standard output.
#include <iostream>

#include "screwmesh/spec/cylindroid_json.h"
#include "screwmesh/spec/screw_json.h"
#include "screwmesh/spec/synthesis_json.h"
#include "subcommands.h"

namespace screwmesh::cli {

namespace {

// Reads inv.inputs[0], calls compute, prints the result; exceptions propagate to main.
int run_json_command(const Invocation& inv, spec::json (*compute)(const spec::json& input)) {
  const spec::json out = compute(spec::read_json_input(inv.inputs.at(0)));
  std::cout << spec::dumped(out) << '\n';
  return 0;
}

}  // namespace

int run_screw(const Invocation& inv) { return run_json_command(inv, spec::compute_screw); }
int run_cylindroid(const Invocation& inv) { return run_json_command(inv, spec::compute_cylindroid); }
int run_synth(const Invocation& inv) { return run_json_command(inv, spec::compute_synth); }

}  // namespace screwmesh::cli
