// screwmesh synth: three-position synthesis of spatial RR dyads (CONTRACT.md; Perez Gracia ch. 5).
// Input {"positions": [transform ×3]} or {"relative_screws": [displacement ×2]}, with an optional
// "description" string. Output the two dyads in the world frame (moving axis at position 1), and
// the proof and context: the joint angles and residual per position, Modified Yu's coordinates and
// the design-equation residuals per dyad, the Bennett linkage, the cylindroid's principal frame.
#include "json_command.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "subcommands.h"

namespace screwmesh::cli {

namespace {

constexpr double kToDeg = 180.0 / M_PI;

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

geom::RRSynthesis synthesize_task(const json& in) {
  check_keys(in, "", {"positions", "relative_screws", "description"});
  if (in.contains("description") && !in["description"].is_string())
    throw core::InputError("description", "expected a string");
  const bool positions = in.contains("positions"), screws = in.contains("relative_screws");
  if (positions && screws)
    throw core::InputError("relative_screws", "give \"positions\" or \"relative_screws\", not both");
  if (positions) {
    const json& p = in["positions"];
    if (!p.is_array() || p.size() != 3) throw core::InputError("positions", "expected an array of 3 transforms");
    std::array<geom::RigidTransform, 3> t;
    for (std::size_t i = 0; i < 3; ++i) t[i] = read_transform(p[i], index_path("positions", i));
    return geom::synthesize_rr(t, "positions");
  }
  if (screws) {
    const json& s = in["relative_screws"];
    if (!s.is_array() || s.size() != 2)
      throw core::InputError("relative_screws", "expected an array of 2 displacements (S12, S13)");
    return geom::synthesize_rr(read_displacement(s[0], "relative_screws[0]"),
                               read_displacement(s[1], "relative_screws[1]"), "relative_screws");
  }
  throw core::InputError("input", "missing: give \"positions\" or \"relative_screws\"");
}

json compute_synth(const json& in) { return synthesis_json(synthesize_task(in)); }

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

int run_synth(const Invocation& inv) { return run_json_command(inv, compute_synth); }

}  // namespace screwmesh::cli
