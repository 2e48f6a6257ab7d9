#include "screwmesh/geom/two_screw_cylindroid.h"

#include <cmath>

#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"

namespace screwmesh::geom {

namespace {

// A unit direction from a screw given in code (the CLI has checked unit length already).
Vec3 checked_direction(const Screw& s, const std::string& field) {
  const Vec3& v = s.axis.direction;
  if (!v.allFinite() || !s.axis.moment.allFinite() || !std::isfinite(s.pitch))
    throw core::InputError(field, "screw has a non-finite entry");
  const double n = v.norm();
  if (n == 0.0) throw core::InputError(field, "screw has a zero direction");
  return v / n;
}

// Parallel axes: their 2-system holds the pure translation S_B − S_A (real parts cancel), so the
// cylindroid has gone to infinity: no nodal line, no principal axes. Refuse, saying which case.
[[noreturn]] void refuse_parallel(const Line& la, const Line& lb, double pa, double pb,
                                  double sin_delta) {
  const Vec3 q = lb.point();
  const double scale = std::max({1.0, la.point().norm(), q.norm(), std::abs(pa), std::abs(pb)});
  const bool coaxial = la.distance_to(q) <= 1e-12 * scale;
  if (coaxial && std::abs(pb - pa) <= 1e-12 * scale)
    throw core::InputError("screws[1]", "the same screw as screws[0]"
                                        " (up to sign): two multiples of one screw span a 1-system, not a cylindroid");
  throw core::InputError("screws[1]", std::string(coaxial ? "coaxial with " : "axis parallel to ") + "screws[0]" +
                               " (sin δ = " + core::short_number(sin_delta) +
                               "): the 2-system holds a pure translation and has no cylindroid");
}

}  // namespace

TwoScrewCylindroid TwoScrewCylindroid::from_screws(const Screw& a, const Screw& b) {
  const Vec3 sa = checked_direction(a, "screws[0]");
  const Vec3 sb = checked_direction(b, "screws[1]");
  const Line la = Line::from_plucker(sa, a.axis.moment), lb = Line::from_plucker(sb, b.axis.moment);
  const Vec3 n = sa.cross(sb);
  const double sin_delta = n.norm(), cos_delta = sa.dot(sb);
  if (sin_delta < kMinSinDelta) refuse_parallel(la, lb, a.pitch, b.pitch, sin_delta);

  TwoScrewCylindroid c;
  c.screw_a = {la, a.pitch};
  c.screw_b = {lb, b.pitch};
  const Vec3 z = n / sin_delta;
  // Feet of the common normal: pa + ta sa and pb + tb sb with (foot_b − foot_a) ∥ n.
  const Vec3 pa = la.point(), pb = lb.point(), w = pb - pa;
  const double nn = sin_delta * sin_delta;
  c.foot_a = pa + (w.cross(sb).dot(n) / nn) * sa;
  c.foot_b = pb + (w.cross(sa).dot(n) / nn) * sb;
  c.delta = std::atan2(sin_delta, cos_delta);
  c.d = w.dot(z);

  const double dp = b.pitch - a.pitch;  // ΔP = P_B − P_A
  const double cot_delta = cos_delta / sin_delta;
  const double h = std::hypot(c.d, dp);
  const double scale = std::max({std::abs(a.pitch), std::abs(b.pitch), pa.norm(), pb.norm()});
  c.kind = (h == 0.0 || h <= 1e-14 * scale) ? CylindroidKind::pencil : CylindroidKind::cylindroid;
  if (c.kind == CylindroidKind::cylindroid) {
    // docs/conventions.md form of eq. (3.13): both arguments of eq. 3.12 times sin δ > 0, so that A ≥ 0.
    c.sigma = std::atan2(c.d * sin_delta - dp * cos_delta, c.d * cos_delta + dp * sin_delta);
    c.amplitude = h / (2.0 * sin_delta);  // eq. (3.17): P_max − P_min = √(ΔP² + d²) / sin δ
  }  // a pencil has every pair of perpendicular generators as principal axes: keep X = s_A, σ = 0
  c.z0 = 0.5 * (c.d - dp * cot_delta);                                // eq. (3.20), z_A = 0
  const double mean = 0.5 * (a.pitch + b.pitch + c.d * cot_delta);  // eq. (3.17), sum / 2
  c.pitch_max = mean + c.amplitude;
  c.pitch_min = mean - c.amplitude;

  const double half = 0.5 * c.sigma;
  const Vec3 x = std::cos(half) * sa + std::sin(half) * z.cross(sa);
  c.principal_frame.rotation.col(0) = x;
  c.principal_frame.rotation.col(1) = z.cross(x);
  c.principal_frame.rotation.col(2) = z;
  c.principal_frame.translation = c.foot_a + c.z0 * z;
  return c;
}

std::array<Vec3, 2> TwoScrewCylindroid::ends() const {
  const Vec3 z = amplitude * nodal_direction();
  return {centre() - z, centre() + z};
}

double TwoScrewCylindroid::pitch_at(double theta) const {
  return screw_a.pitch + amplitude * (std::cos(sigma) - std::cos(2.0 * theta - sigma));
}

double TwoScrewCylindroid::distance_at(double theta) const {
  return amplitude * (std::sin(sigma) + std::sin(2.0 * theta - sigma));
}

Screw TwoScrewCylindroid::principal_generator(double phi) const {
  const Mat3& r = principal_frame.rotation;
  const double c = std::cos(phi), s = std::sin(phi);
  const double c2 = c * c - s * s, s2 = 2.0 * s * c;
  const Vec3 dir = c * r.col(0) + s * r.col(1);
  const Vec3 point = centre() + (amplitude * s2) * r.col(2);
  const double mean = 0.5 * (pitch_max + pitch_min);
  return {Line{dir, point.cross(dir)}, mean - amplitude * c2};
}

std::array<double, 2> TwoScrewCylindroid::combination(double theta) const {
  // eq. (3.8) with θ_A = 0, θ_B = δ
  const double s = std::sin(delta);
  return {std::sin(delta - theta) / s, std::sin(theta) / s};
}

double TwoScrewCylindroid::circle_residual(double pitch, double z) const {
  const double mean = 0.5 * (pitch_max + pitch_min);
  return (pitch - mean) * (pitch - mean) + (z - z0) * (z - z0) - amplitude * amplitude;
}

double TwoScrewCylindroid::canonical_residual(const Vec3& world_point) const {
  const Vec3 p = principal_frame.inverse().apply_point(world_point);
  return p.z() * (p.x() * p.x() + p.y() * p.y()) - (pitch_max - pitch_min) * p.x() * p.y();
}

}  // namespace screwmesh::geom
