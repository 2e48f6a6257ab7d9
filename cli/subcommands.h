#pragma once
// Entry points of the subcommands; commands.cpp lists them in one table.
#include "command.h"
#include "json_io.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/core/input_error.h"
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/geom/two_screw_cylindroid.h"

#include <vector>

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
// The output of the {"line_displacement"} form for f, with the generators at alphas (radians).
json finite_screw_cylindroid_json(const geom::FiniteScrewCylindroid& f, const std::vector<double>& alphas = {});
// The "combine" option at path p: {"alphas": [deg, deg]} or {"slopes": [e1, e2]}, "mu": [μ1, μ2],
// optional "r4" → the combined screw's slope, α, normalising factor, n, ζ⊥, λ, p, θ (eqs. 36-37).
json combine_generators_json(const geom::FiniteScrewCylindroid& f, const json& c, const std::string& p);
// The {"screws": [screw, screw]} form: the 2-system of two screws; optional "samples": N generators.
json compute_cylindroid_of_screws(const json& in);
// The output of the {"screws"} form for c, with `samples` generators (0: none).
json two_screw_cylindroid_json(const geom::TwoScrewCylindroid& c, int samples = 0);
// screwmesh synth: {"positions": [transform ×3]} or {"relative_screws": [displacement ×2]} → the
// two RR dyads, their Bennett linkage and the proof (cmd_synth.cpp).
json compute_synth(const json& in);
// The JSON of a synthesis (compute_synth's output).
json synthesis_json(const geom::RRSynthesis& r);
int run_synth(const Invocation& inv);

// screwmesh sweep TASKS --out RESULTS [--shard K/N] [--what …], --random N --seed S, merge,
// summary: a design study over many tasks (cmd_sweep.cpp, docs/sweeps.md); its usage text.
int run_sweep_command(const Invocation& inv);
std::string_view sweep_usage();

// screwmesh check FILE... [--print]: {"files": [{path, triangles, closed, manifold, outward,
// self_intersecting, volume, valid, …}]}, with --print each file's "print" (mesh::analyze_print);
// exit 0 when all are valid, 3 otherwise, 2 when a file cannot be read (nothing is printed then).
int run_check(const Invocation& inv);
// check's "files" entries for meshes read from paths (named as given), each with "print" when
// print is set (the Python module's check).
json check_json(const std::vector<core::TriangleMesh>& meshes, const std::vector<std::string>& paths, bool print);

}  // namespace screwmesh::cli
