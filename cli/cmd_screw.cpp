// screwmesh screw: the finite screw of a rigid displacement (docs/cli.md).
#include "json_command.h"
#include "subcommands.h"

namespace screwmesh::cli {

json compute_screw(const json& in) {
  check_keys(in, "", {"transform", "from", "to"});
  geom::RigidTransform d;
  if (in.contains("transform")) {
    if (in.contains("from") || in.contains("to"))
      throw core::InputError("transform", "give either \"transform\" or \"from\" and \"to\", not both");
    d = read_transform(in["transform"], "transform");
  } else {
    const auto from = read_transform(require(in, "", "from"), "from");
    const auto to = read_transform(require(in, "", "to"), "to");
    d = to * from.inverse();  // D = to · from⁻¹, in the world frame
  }
  return displacement_json(geom::FiniteScrew::from_transform(d));
}

int run_screw(const Invocation& inv) { return run_json_command(inv, compute_screw); }

}  // namespace screwmesh::cli
