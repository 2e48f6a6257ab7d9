// screwmesh cylindroid, input {"line_displacement": {"g1", "v1", "g2", "v2"}}: the finite screw
// cylindroid of a directed line with a point on it carried from place 1 to place 2
// (Ramahi-Tokad), in world coordinates, with Parkin's pitch (R4 = 0).
#include <cmath>
#include <vector>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/spec/read_task.h"
#include "screwmesh/spec/cylindroid_json.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"

namespace screwmesh::spec {

namespace {
constexpr long long kMaxGenerators = 100000;

// The α (radians) of the generators the input asks for: "alphas" (degrees, each in [−180, 180])
// or "samples": N, the N generators α = −180° + 360° k / N, k = 0 … N−1 (α = ±180° is one line).
std::vector<double> requested_alphas(const json& in) {
  std::vector<double> out;
  if (in.contains("alphas") && in.contains("samples"))
    throw core::InputError("samples", "give either \"alphas\" or \"samples\", not both");
  if (in.contains("alphas")) {
    const json& a = in["alphas"];
    if (!a.is_array() || a.size() > kMaxGenerators)
      throw core::InputError("alphas", "expected an array of at most " + std::to_string(kMaxGenerators) +
                                           " angles in degrees");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double deg = read_number(a[i], index_path("alphas", i));
      if (std::abs(deg) > 180.0) throw core::InputError(index_path("alphas", i), "outside [-180, 180] degrees");
      out.push_back(deg / core::kDegreesPerRadian);
    }
  }
  if (in.contains("samples")) {
    const json& s = in["samples"];
    if (!s.is_number_integer() || s.get<long long>() < 1 || s.get<long long>() > kMaxGenerators)
      throw core::InputError("samples", "expected an integer from 1 to " + std::to_string(kMaxGenerators));
    const long long n = s.get<long long>();
    for (long long k = 0; k < n; ++k) out.push_back(-M_PI + 2.0 * M_PI * static_cast<double>(k) / n);
  }
  return out;
}

geom::Screw generator_screw(const geom::FiniteScrewCylindroid& f, double alpha) {
  return {f.generator(alpha), f.parkin_pitch(alpha)};
}

// A generator as a contract `screw` (Parkin pitch) and `displacement` at once.
json generator_json(const geom::FiniteScrewCylindroid& f, double alpha) {
  json g = to_json(generator_screw(f, alpha));
  g["alpha_deg"] = alpha * core::kDegreesPerRadian;
  g["angle_deg"] = f.angle(alpha) * core::kDegreesPerRadian;
  g["translation"] = f.slide(alpha);
  g["nodal_point"] = to_json(f.nodal_point(alpha));
  return g;
}
}  // namespace

json compute_cylindroid_of_line_displacement(const json& in) {
  check_keys(in, "", {"line_displacement", "alphas", "samples", "combine"});
  const pipeline::LineDisplacementTask t = read_line_displacement(require(in, "", "line_displacement"), "line_displacement");
  const geom::FiniteScrewCylindroid f = [&] {
    try {
      return geom::FiniteScrewCylindroid(t.g1, t.v1, t.g2, t.v2);
    } catch (const core::InputError& e) {
      throw rerooted(e, "line_displacement", "");
    }
  }();
  json out = finite_screw_cylindroid_json(f, requested_alphas(in));
  if (in.contains("combine")) out["combination"] = combine_generators_json(f, in["combine"], "combine");
  return out;
}

json finite_screw_cylindroid_json(const geom::FiniteScrewCylindroid& f, const std::vector<double>& alphas) {
  json out;
  const bool pencil = !(f.half_length() > 0.0);
  out["kind"] = pencil ? "pencil" : "cylindroid";
  out["nodal_line"] = {{"point", to_json(f.centre())}, {"direction", to_json(f.nodal_line().direction)}};
  const auto central = f.central_alphas();
  const geom::Screw axis_max = generator_screw(f, central[0]), axis_min = generator_screw(f, central[1]);
  out["principal_axes"] = json::array({to_json(axis_max), to_json(axis_min)});
  out["principal_alphas_deg"] = json::array({central[0] * core::kDegreesPerRadian, central[1] * core::kDegreesPerRadian});
  out["pitch_max"] = axis_max.pitch;
  out["pitch_min"] = axis_min.pitch;
  out["ends"] = json::array({to_json(f.end_point(0)), to_json(f.end_point(1))});
  out["ends_alpha_deg"] = json::array({f.alpha_y1() * core::kDegreesPerRadian, f.alpha_y2() * core::kDegreesPerRadian});
  out["ends_y"] = json::array({f.y1(), f.y2()});
  out["y_mid"] = f.y_mid();
  out["d"] = f.d();
  out["h"] = f.h();
  out["beta_deg"] = f.beta() * core::kDegreesPerRadian;
  out["basis"] = {{"alpha_0", to_json(f.basis_alpha_0())}, {"alpha_pi", to_json(f.basis_alpha_pi())}};
  out["sticher_frame"] = to_json(f.sticher_to_world());
  if (pencil)
    out["note"] = f.cos_beta() == 0.0
                      ? "g2 = -g1: every screw is a half turn about a line through the midpoint of v1 v2 "
                        "(a flat pencil); h is measured from the feet through that midpoint"
                      : "every generator meets the nodal line at one point (a flat pencil)";
  if (!alphas.empty()) {
    json gens = json::array();
    for (double a : alphas) gens.push_back(generator_json(f, a));
    out["generators"] = std::move(gens);
  }
  return out;
}

}  // namespace screwmesh::spec
