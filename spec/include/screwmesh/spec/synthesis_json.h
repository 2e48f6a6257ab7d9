#pragma once
// The `synth` subcommand's JSON (docs/cli.md; Perez Gracia ch. 5): {"positions": [transform ×3]}
// or {"relative_screws": [displacement ×2]} → the two RR dyads, their Bennett linkage and the proof.
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/spec/json_io.h"

namespace screwmesh::spec {

// The synthesis of the input, as synthesis_json shapes it; InputError naming the JSON path.
json compute_synth(const json& in);
// The JSON of a synthesis (angles in degrees, lengths in the input's unit).
json synthesis_json(const geom::RRSynthesis& r);

}  // namespace screwmesh::spec
