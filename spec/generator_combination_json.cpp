// The "combine" option of screwmesh cylindroid {"line_displacement"}: Ramahi-Tokad eqs. (36)-(37)
// and Example 2 — μ1 ℘(α1) + μ2 ℘(α2) of two generators and the physical properties of the
// screw it gives.
#include <cmath>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/geom/generator_combination.h"
#include "screwmesh/spec/cylindroid_json.h"

namespace screwmesh::spec {

namespace {

// Two numbers at path, as an array.
std::array<double, 2> read_pair(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) throw core::InputError(path, "expected an array of two numbers");
  return {read_number(j[0], index_path(path, 0)), read_number(j[1], index_path(path, 1))};
}

}  // namespace

json combine_generators_json(const geom::FiniteScrewCylindroid& f, const json& c, const std::string& p) {
  check_keys(c, p, {"alphas", "slopes", "mu", "r4"});
  if (c.contains("alphas") == c.contains("slopes"))
    throw core::InputError(p, "give the two generators by exactly one of \"alphas\" (degrees) or \"slopes\" (e, eq. 20)");
  std::array<double, 2> alpha{};
  if (c.contains("alphas")) {
    const auto deg = read_pair(c["alphas"], child_path(p, "alphas"));
    for (int i = 0; i < 2; ++i) {
      if (std::abs(deg[i]) > 180.0) throw core::InputError(index_path(child_path(p, "alphas"), i), "outside [-180, 180] degrees");
      alpha[i] = deg[i] / core::kDegreesPerRadian;
    }
  } else {
    // e = tan(α/2) / sin β (eq. 20), so α = 2 atan(e sin β)
    const auto e = read_pair(c["slopes"], child_path(p, "slopes"));
    for (int i = 0; i < 2; ++i) alpha[i] = 2.0 * std::atan(e[i] * f.sin_beta());
  }
  const auto mu = read_pair(require(c, p, "mu"), child_path(p, "mu"));
  const double r4 = c.contains("r4") ? read_number(c["r4"], child_path(p, "r4")) : 0.0;
  geom::GeneratorCombination g;
  try {
    g = geom::combine_generators(f, alpha[0], mu[0], alpha[1], mu[1], r4);
  } catch (const core::InputError& e) {
    throw rerooted(e, p, "mu");
  }
  return {{"alphas_deg", {alpha[0] * core::kDegreesPerRadian, alpha[1] * core::kDegreesPerRadian}},
          {"slope", g.slope},
          {"alpha_deg", g.alpha * core::kDegreesPerRadian},
          {"normalising_factor", g.normalising_factor},
          {"direction", to_json(g.direction)},
          {"point", to_json(g.point)},
          {"translation", g.translation},
          {"pitch", g.pitch},
          {"angle_deg", g.angle * core::kDegreesPerRadian},
          {"angle_from_pitch_deg", number_or_null(g.angle_from_pitch * core::kDegreesPerRadian)}};
}

}  // namespace screwmesh::spec
