#pragma once
// The `screw` subcommand's JSON (docs/cli.md): a rigid displacement in, its finite screw out.
#include "screwmesh/spec/json_io.h"

namespace screwmesh::spec {

// Input {"transform"} or {"from", "to"} (4×4 rigid transforms, lengths in the input's unit);
// output the displacement's finite screw (direction, point, angle_deg, translation, pitch, kind).
json compute_screw(const json& in);

}  // namespace screwmesh::spec
