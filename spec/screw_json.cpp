// compute_screw: the finite screw of a rigid displacement (docs/cli.md, "screw").
#include "screwmesh/spec/screw_json.h"

namespace screwmesh::spec {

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

}  // namespace screwmesh::spec
