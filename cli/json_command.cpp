#include "json_command.h"

#include <iostream>

namespace screwmesh::cli {

int run_json_command(const Invocation& inv, json (*compute)(const json& input)) {
  const json out = compute(read_json_input(inv.inputs.at(0)));
  std::cout << dumped(out) << '\n';
  return 0;
}

}  // namespace screwmesh::cli
