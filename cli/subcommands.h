#pragma once
// Entry points of the subcommands; commands.cpp lists them in one table.
#include "command.h"
#include "json_io.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/core/input_error.h"
#include "screwmesh/geom/rr_synthesis.h"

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
// The {"g1", "v1", "g2", "v2"} object at path as a finite screw cylindroid, lengths times scale.
geom::FiniteScrewCylindroid read_line_displacement(const json& ld, const std::string& path, double scale = 1.0);
// The "combine" option at path p: {"alphas": [deg, deg]} or {"slopes": [e1, e2]}, "mu": [μ1, μ2],
// optional "r4" → the combined screw's slope, α, normalising factor, n, ζ⊥, λ, p, θ (eqs. 36-37).
json combine_generators_json(const geom::FiniteScrewCylindroid& f, const json& c, const std::string& p);
// The {"screws": [screw, screw]} form: the 2-system of two screws; optional "samples": N generators.
json compute_cylindroid_of_screws(const json& in);
// screwmesh synth: {"positions": [transform ×3]} or {"relative_screws": [displacement ×2]} → the
// two RR dyads, their Bennett linkage and the proof (cmd_synth.cpp).
json compute_synth(const json& in);
// The synthesis of a {"positions"} or {"relative_screws"} input, and its JSON (compute_synth).
geom::RRSynthesis synthesize_task(const json& in);
json synthesis_json(const geom::RRSynthesis& r);
int run_synth(const Invocation& inv);

// screwmesh check FILE...: {"files": [{path, triangles, closed, manifold, outward,
// self_intersecting, volume, valid, …}]}; exit 0 when all are valid, 3 otherwise, 2 when a file
// cannot be read (nothing is printed then).
int run_check(const Invocation& inv);

}  // namespace screwmesh::cli
