#include "screwmesh/mesh/ruled_surface_sampling.h"

#include <algorithm>
#include <cmath>

#include "length_checks.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

// One generator in the surface frame (a rigid frame changes no distance).
struct Sample {
  double u;
  geom::Vec3 foot, direction;
};

Sample sample_at(const RuledSurface& s, double u) {
  const geom::Line g = s.generator(u);
  return {u, g.point(), g.direction};
}

// Bisects [a, b] until its chord meets both tolerances, appending the accepted right ends to out.
struct Refiner {
  const RuledSurface& s;
  double half_error;  // allowance of the u-chord (mid-generator deviation)
  double max_chord;   // allowance of |Δ direction| between neighbours (twist term)
  double min_du;      // bisection floor (a discontinuous generator)
  std::vector<double>& out;

  double deviation(const Sample& a, const Sample& m, const Sample& b) const {
    // S(m, t) − (S(a, t) + S(b, t))/2 is affine in t; its norm is convex and peaks at t0 or t1.
    const geom::Vec3 dp = m.foot - 0.5 * (a.foot + b.foot);
    const geom::Vec3 dd = m.direction - 0.5 * (a.direction + b.direction);
    return std::max((dp + s.t0 * dd).norm(), (dp + s.t1 * dd).norm());
  }

  void refine(const Sample& a, const Sample& b, int depth) {
    const Sample m = sample_at(s, 0.5 * (a.u + b.u));
    const bool fine = deviation(a, m, b) <= half_error && (b.direction - a.direction).norm() <= max_chord;
    if (fine || b.u - a.u <= min_du || depth >= 60) {
      out.push_back(b.u);
      return;
    }
    refine(a, m, depth + 1);
    refine(m, b, depth + 1);
  }
};

void check_range(double lo, double hi, const char* field) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw core::InputError(field, "must be a finite range with lower < upper");
}

}  // namespace

RuledSurfaceSampling sample_ruled_surface(const RuledSurface& s, double chordal_error) {
  detail::require_positive_length(chordal_error, "chordal_error");
  check_range(s.u0, s.u1, "u");
  check_range(s.t0, s.t1, "t");
  const double eps = chordal_error;
  // Half of the error goes to the chord across generators, half to the twist of each grid cell:
  // a cell of direction chord c and height h deviates from its two triangles by at most c h / 4.
  // The chord that the u-test alone would leave at the far end (c² |t| / 8 ≈ eps / 2) sets the
  // twist allowance, capped so that a turn is never skipped between two samples.
  const double reach = std::max({std::abs(s.t0), std::abs(s.t1), eps});
  const double max_chord = std::min(std::sqrt(4.0 * eps / reach), 0.25);
  const auto t_cells = static_cast<std::size_t>(std::max(1.0, std::ceil((s.t1 - s.t0) * max_chord / (2.0 * eps))));

  RuledSurfaceSampling out;
  out.t.resize(t_cells + 1);
  for (std::size_t j = 0; j <= t_cells; ++j)
    out.t[j] = j == t_cells ? s.t1 : s.t0 + (s.t1 - s.t0) * static_cast<double>(j) / static_cast<double>(t_cells);

  // A few uniform intervals first so that bisection starts below the scale of any feature.
  constexpr int initial_intervals = 16;
  Refiner refiner{s, 0.5 * eps, max_chord, (s.u1 - s.u0) * 1e-12, out.u};
  out.u.push_back(s.u0);
  Sample a = sample_at(s, s.u0);
  for (int k = 1; k <= initial_intervals; ++k) {
    const double u = k == initial_intervals ? s.u1 : s.u0 + (s.u1 - s.u0) * k / initial_intervals;
    const Sample b = sample_at(s, u);
    refiner.refine(a, b, 0);
    a = b;
  }
  return out;
}

}  // namespace screwmesh::mesh
