#pragma once
// The `cylindroid` subcommand's JSON (docs/cli.md): one input form per source of the cylindroid,
// each checking its own keys and writing its own output.
#include <string>
#include <vector>

#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/geom/two_screw_cylindroid.h"
#include "screwmesh/spec/json_io.h"

namespace screwmesh::spec {

// Dispatches on the key that names the source: {"line_displacement"} or {"screws"}.
json compute_cylindroid(const json& in);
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

}  // namespace screwmesh::spec
