// compute_synth: three-position synthesis of spatial RR dyads (docs/cli.md, "synth"; Perez Gracia ch. 5).
// Input {"positions": [transform ×3]} or {"relative_screws": [displacement ×2]}, with an optional
// "description" string. Output the two dyads in the world frame (moving axis at position 1), and
// the proof and context: the joint angles and residual per position, Modified Yu's coordinates and
// the design-equation residuals per dyad, the Bennett linkage, the cylindroid's principal frame.
#include "screwmesh/spec/synthesis_json.h"
#include "screwmesh/core/angle_units.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/spec/read_task.h"

namespace screwmesh::spec {

namespace {

constexpr double kToDeg = core::kDegreesPerRadian;

json dyad_lines(const geom::RRDyad& d) {
  return {{"fixed_axis", to_json(d.fixed_axis)}, {"moving_axis", to_json(d.moving_axis)}};
}

json dyad_json(const geom::SynthesizedDyad& d) {
  json out = dyad_lines(d.world);
  out["principal"] = dyad_lines(d.principal);
  out["modified_yu"] = {{"a", d.yu.a}, {"b", d.yu.b}, {"c", d.yu.c}, {"kappa_deg", d.yu.kappa * kToDeg}};
  json reach = json::array();
  for (const auto& r : d.reach)
    reach.push_back({{"theta_deg", r.theta * kToDeg}, {"phi_deg", r.phi * kToDeg}, {"residual", r.residual}});
  out["positions"] = reach;
  out["design_residuals"] = {{"rotation", d.design.rotation},      // algeq1, algeq2 (eq. 4.21)
                             {"translation", d.design.translation},  // algeq3, algeq4 (eq. 4.22)
                             {"cylindroid", d.design.cylindroid}};   // eq. 4.20
  return out;
}

json principal_frame_json(const geom::TwoScrewCylindroid& c) {
  return {{"transform", to_json(c.principal_frame)},
          {"nodal_line", {{"point", to_json(c.centre())}, {"direction", to_json(c.nodal_direction())}}},
          {"pitch_max", c.pitch_max},
          {"pitch_min", c.pitch_min},
          {"sigma_deg", c.sigma * kToDeg},
          {"z0", c.z0}};
}

json bennett_json(const geom::BennettDimensions& b) {
  return {{"r", b.r},
          {"rho_deg", b.rho * kToDeg},
          {"p", b.p},
          {"xi_deg", b.xi * kToDeg},
          {"sin_rho_over_r", std::sin(b.rho) / b.r},
          {"sin_xi_over_p", std::sin(b.xi) / b.p},
          {"residuals",
           {{"crank_lengths", b.crank_mismatch},
            {"link_lengths", b.link_mismatch},
            {"twists", b.twist_mismatch},
            {"bennett_ratio", b.ratio_residual}}}};
}

}  // namespace

namespace {

// The synthesis of a {"positions"} or {"relative_screws"} input.
geom::RRSynthesis synthesize_input(const json& in) {
  check_keys(in, "", {"positions", "relative_screws", "description"});
  if (in.contains("description") && !in["description"].is_string())
    throw core::InputError("description", "expected a string");
  const bool positions = in.contains("positions"), screws = in.contains("relative_screws");
  if (positions && screws)
    throw core::InputError("relative_screws", "give \"positions\" or \"relative_screws\", not both");
  if (!positions && !screws) throw core::InputError("input", "missing: give \"positions\" or \"relative_screws\"");
  try {
    if (positions) return geom::synthesize_rr(read_positions(in["positions"], "positions").positions);
    const pipeline::RelativeScrewsTask t = read_relative_screws(in["relative_screws"], "relative_screws");
    return geom::synthesize_rr(t.s12, t.s13);
  } catch (const core::InputError& e) {
    throw rerooted(e, "", "");
  }
}

}  // namespace

json compute_synth(const json& in) { return synthesis_json(synthesize_input(in)); }

json synthesis_json(const geom::RRSynthesis& r) {
  json out;
  out["dyads"] = json::array({dyad_json(r.dyads[0]), dyad_json(r.dyads[1])});
  out["bennett"] = bennett_json(r.bennett);
  out["principal_frame"] = principal_frame_json(r.cylindroid);
  out["relative_screws"] = json::array({displacement_json(r.relative_screws[0]),
                                        displacement_json(r.relative_screws[1])});
  out["scale"] = r.scale;
  out["max_residual"] = r.max_residual;
  out["relative_residual"] = r.relative_residual;
  return out;
}

}  // namespace screwmesh::spec
