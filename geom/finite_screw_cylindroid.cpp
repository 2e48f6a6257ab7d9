#include "screwmesh/geom/finite_screw_cylindroid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"

namespace screwmesh::geom {

namespace {

Vec3 checked_direction(const Vec3& g, const std::string& field) {
  if (!g.allFinite()) throw core::InputError(field, "not a finite vector");
  const double n = g.norm();
  if (!(n > 0.0)) throw core::InputError(field, "zero vector where a unit direction is needed");
  return g / n;
}

Vec3 checked_point(const Vec3& v, const std::string& field) {
  if (!v.allFinite()) throw core::InputError(field, "not a finite vector");
  return v;
}

}  // namespace

FiniteScrewCylindroid::FiniteScrewCylindroid(const Vec3& g1, const Vec3& v1, const Vec3& g2,
                                             const Vec3& v2)
    : g1_(checked_direction(g1, "g1")),
      v1_(checked_point(v1, "v1")),
      g2_(checked_direction(g2, "g2")),
      v2_(checked_point(v2, "v2")) {
  // β from the half-angle pair: |g1 − g2| = 2 sin β, |g1 + g2| = 2 cos β (docs/conventions.md, misprint 4: obtuse
  // angles between g1 and g2 are β > π/4), accurate at both ends where atan2(|g1×g2|, g1·g2)
  // loses half its digits.
  const Vec3 diff = g1_ - g2_, sum = g1_ + g2_;
  const double nd = diff.norm(), ns = sum.norm(), r = std::hypot(nd, ns);
  sb_ = nd / r;
  cb_ = ns / r;
  beta_ = std::atan2(nd, ns);
  const Vec3 w = v1_ - v2_;
  if (sb_ <= kParallelTolerance) {
    const double scale = std::max({1.0, v1_.norm(), v2_.norm()});
    if (w.norm() <= 1e-12 * scale)
      throw core::InputError("v2",
                       "v2 = v1 and g2 = g1: the identity displacement, which every screw of "
                       "zero slide performs (no cylindroid)");
    throw core::InputError("g2",
                     "g2 is parallel to g1 (angle " + core::scientific(2.0 * beta_, 1) +
                         " rad): the screw axes are parallel lines (a pure translation or a "
                         "rotation about an axis parallel to g1) and the cylindroid has no nodal line");
  }
  y_ = diff / nd;
  const Vec3 zs = sum - sum.dot(y_) * y_;
  if (zs.norm() > 0.0) {
    z_ = zs.normalized();
    x_ = y_.cross(z_);
  } else {
    // Exactly antiparallel: every perpendicular of the two parallel lines is a common one; take
    // the one joining them (any, if they coincide). The limiting cylindroid is a flat pencil.
    const Vec3 sep = w - w.dot(y_) * y_;
    x_ = sep.norm() > 0.0 ? Vec3(sep.normalized()) : any_perpendicular(y_);
    z_ = x_.cross(y_);
  }
  axes_.col(0) = x_;
  axes_.col(1) = y_;
  axes_.col(2) = z_;
  // In Sticher's frame v1 = (d, q sin β, q cos β), v2 = (−d, −(q+h) sin β, (q+h) cos β).
  d_ = 0.5 * w.dot(x_);
  hc_ = -w.dot(z_);
  h_ = cb_ > 0.0 ? hc_ / cb_ : 0.0;  // exactly antiparallel: the feet are free, put them at h = 0
  // C0 = (0, −h sin β / 2, 0): the midpoint of v1 v2 moved back along z by (2q + h) cos β / 2.
  c0_ = 0.5 * (v1_ + v2_) - (0.5 * (cb_ / sb_) * w.dot(y_)) * z_;
  origin_ = c0_ + (0.5 * h_ * sb_) * y_;
}

// ---- general route ------------------------------------------------------------------------

Mat3 FiniteScrewCylindroid::t12() const {
  // eq. (13)/(17): I + sin 2β N12 + (1 − cos 2β) N12², N12 = skew(g1 × g2 / |g1 × g2|)
  const Mat3 n = skew(x_);
  return Mat3::Identity() + (2.0 * sb_ * cb_) * n + (2.0 * sb_ * sb_) * (n * n);
}

Vec3 FiniteScrewCylindroid::xi12() const { return v2_ - t12() * v1_; }

Mat3 FiniteScrewCylindroid::t2(double alpha) const {
  const Mat3 g = skew(g2_);
  const double sh = std::sin(0.5 * alpha);
  return Mat3::Identity() + std::sin(alpha) * g + (2.0 * sh * sh) * (g * g);  // eq. (15)
}

Mat3 FiniteScrewCylindroid::t1(double alpha) const { return t2(alpha) * t12(); }

Vec3 FiniteScrewCylindroid::xi1(double alpha) const { return v2_ - t1(alpha) * v1_; }

RigidTransform FiniteScrewCylindroid::displacement(double alpha) const {
  const Mat3 t = t2(alpha);
  const RigidTransform s2{t, v2_ - t * v2_};  // the zero-slide screw matrix $2α about L2
  return s2 * h12();                          // eq. (14)
}

FiniteScrew FiniteScrewCylindroid::screw_general(double alpha) const {
  return FiniteScrew::from_transform(displacement(alpha));
}

// ---- closed forms -------------------------------------------------------------------------

FiniteScrewCylindroid::Half FiniteScrewCylindroid::half(double alpha) const {
  const double s = std::sin(0.5 * alpha), c = std::cos(0.5 * alpha);
  return {s, c, s * s + sb_ * sb_ * c * c};  // D ≥ sin²β > 0
}

double FiniteScrewCylindroid::u_of(const Half& q) const {
  // eq. (21) times cos²(α/2), measured from Yπ = −h sin β / 2:
  // Y − Yπ = −cos β c (2 d s + h cos β sin β c) / (2 D), D = s² + sin²β c².
  return -cb_ * q.c * (2.0 * d_ * q.s + hc_ * sb_ * q.c) / (2.0 * q.dd);
}

double FiniteScrewCylindroid::angle(double alpha) const {
  const Half q = half(alpha);
  // eq. (19): tan(θ/2) = √(sin²β + tan²(α/2)) / cos β = √D / (c cos β)
  return 2.0 * std::atan2(std::sqrt(q.dd), q.c * cb_);
}

double FiniteScrewCylindroid::slide(double alpha) const {
  const Half q = half(alpha);
  // eq. (19): λ = (h cos β tan(α/2) − 2 d sin β) / √(sin²β + tan²(α/2))
  return (hc_ * q.s - 2.0 * d_ * sb_ * q.c) / std::sqrt(q.dd);
}

double FiniteScrewCylindroid::slope(double alpha) const {
  const Half q = half(alpha);
  return q.s / (q.c * sb_);  // eq. (20)
}

double FiniteScrewCylindroid::nodal_y(double alpha) const {
  const Half q = half(alpha);
  return -0.5 * h_ * sb_ + u_of(q);
}

Vec3 FiniteScrewCylindroid::direction(double alpha) const {
  const Half q = half(alpha);
  // eq. (19): n ∝ (sin β, 0, tan(α/2)) ∝ (c sin β, 0, s)
  return (q.c * sb_ * x_ + q.s * z_) / std::sqrt(q.dd);
}

Vec3 FiniteScrewCylindroid::nodal_point(double alpha) const {
  const Half q = half(alpha);
  return c0_ + u_of(q) * y_;
}

Line FiniteScrewCylindroid::generator_of(double s, double c) const {
  const Half q{s, c, s * s + sb_ * sb_ * c * c};
  const double inv = 1.0 / std::sqrt(q.dd);
  const Vec3 n = (q.c * sb_ * inv) * x_ + (q.s * inv) * z_;
  const Vec3 p = c0_ + u_of(q) * y_;
  return {n, p.cross(n)};
}

Line FiniteScrewCylindroid::generator(double alpha) const {
  return generator_of(std::sin(0.5 * alpha), std::cos(0.5 * alpha));
}

void FiniteScrewCylindroid::sample_generators(double alpha0, double step, std::span<Line> out) const {
  constexpr std::size_t kReseed = 32;
  const double ds = std::sin(0.5 * step), dc = std::cos(0.5 * step);
  double s = 0.0, c = 1.0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (k % kReseed == 0) {
      const double a = alpha0 + static_cast<double>(k) * step;
      s = std::sin(0.5 * a);
      c = std::cos(0.5 * a);
    }
    out[k] = generator_of(s, c);
    const double sn = s * dc + c * ds;  // (s, c) of (α + step)/2
    c = c * dc - s * ds;
    s = sn;
  }
}

Vec3 FiniteScrewCylindroid::surface_point(double alpha, double t) const {
  return nodal_point(alpha) + t * direction(alpha);  // eq. (38)
}

FiniteScrew FiniteScrewCylindroid::screw(double alpha) const {
  const Half q = half(alpha);
  const double root = std::sqrt(q.dd);
  const Vec3 n = (q.c * sb_ / root) * x_ + (q.s / root) * z_;
  const Vec3 p = c0_ + u_of(q) * y_;
  const double theta = 2.0 * std::atan2(root, q.c * cb_);     // as angle(α)
  const double lambda = (hc_ * q.s - 2.0 * d_ * sb_ * q.c) / root;  // as slide(α)
  return {n, p - p.dot(n) * n, theta, lambda, ScrewKind::screw};
}

double FiniteScrewCylindroid::parkin_pitch(double alpha) const {
  const Half q = half(alpha);
  // λ / (2 tan(θ/2)) = c cos β (h cos β s − 2 d sin β c) / (2 D): exactly 0 at α = ±π.
  return q.c * cb_ * (hc_ * q.s - 2.0 * d_ * sb_ * q.c) / (2.0 * q.dd);
}

double FiniteScrewCylindroid::pitch_of_slope(double e, double r4) const {
  // eq. (32): (e h cos β − 2d) / (2 (1 + e²) tan β) + R4
  return (e * hc_ - 2.0 * d_) * cb_ / (2.0 * (1.0 + e * e) * sb_) + r4;
}

// ---- nodal line and extent ----------------------------------------------------------------

double FiniteScrewCylindroid::half_length() const {
  return cb_ * std::sqrt(hc_ * hc_ + 4.0 * d_ * d_) / (4.0 * sb_);
}

double FiniteScrewCylindroid::y_mid() const {
  return -0.5 * h_ * sb_ - hc_ * cb_ / (4.0 * sb_);  // = −h (sin²β + 1) / (4 sin β)
}

double FiniteScrewCylindroid::y1() const { return y_mid() - half_length(); }
double FiniteScrewCylindroid::y2() const { return y_mid() + half_length(); }

Vec3 FiniteScrewCylindroid::centre() const { return c0_ - (hc_ * cb_ / (4.0 * sb_)) * y_; }

Line FiniteScrewCylindroid::nodal_line() const { return Line::from_point_direction(centre(), y_); }

Vec3 FiniteScrewCylindroid::end_point(int i) const {
  return centre() + (i == 0 ? -half_length() : half_length()) * y_;
}

double FiniteScrewCylindroid::phi0() const {
  // Y = Ymid − W cos(2φ − 2φ0) with tan 2φ0 = 2d / (h cos β): Y1 at φ0 (eq. 22's '+' root).
  return 0.5 * std::atan2(2.0 * d_, hc_);
}

double FiniteScrewCylindroid::alpha_of_direction_angle(double phi) const {
  const double w = phi - M_PI * std::ceil(phi / M_PI - 0.5);  // (−π/2, π/2]
  return 2.0 * std::atan2(sb_ * std::sin(w), std::cos(w));
}

double FiniteScrewCylindroid::alpha_y1() const { return alpha_of_direction_angle(phi0()); }
double FiniteScrewCylindroid::alpha_y2() const { return alpha_of_direction_angle(phi0() + M_PI_2); }

std::array<double, 2> FiniteScrewCylindroid::alphas_at(double y) const {
  const double w = half_length();
  if (!(w > 0.0))
    throw core::InputError("Y", "every generator meets the nodal line at Ymid (a flat pencil)");
  const double k = (y_mid() - y) / w;
  if (!(std::abs(k) <= 1.0 + 1e-12))
    throw core::InputError("Y", "outside the ends [Y1, Y2] of the cylindroid");
  const double a = 0.5 * std::acos(std::clamp(k, -1.0, 1.0));
  return {alpha_of_direction_angle(phi0() + a), alpha_of_direction_angle(phi0() - a)};
}

std::array<double, 2> FiniteScrewCylindroid::central_alphas() const {
  return {alpha_of_direction_angle(phi0() + M_PI_4), alpha_of_direction_angle(phi0() - M_PI_4)};
}

std::array<double, 2> FiniteScrewCylindroid::central_slopes() const {
  return {std::tan(phi0() + M_PI_4), std::tan(phi0() - M_PI_4)};
}

// ---- 2-system -----------------------------------------------------------------------------

double FiniteScrewCylindroid::pitch_max() const {
  // p = −(d/2) cot β + W sin(2φ − 2φ0): the pitch circle of radius W centred at Ymid.
  return -0.5 * d_ * cb_ / sb_ + half_length();
}

double FiniteScrewCylindroid::pitch_min() const { return -0.5 * d_ * cb_ / sb_ - half_length(); }

DualVector FiniteScrewCylindroid::unit_screw(double alpha, double r4) const {
  const Line l = generator(alpha);
  return DualVector::from_axis_pitch(l, parkin_pitch(alpha) + r4);  // eq. (24)-(25)
}

Screw FiniteScrewCylindroid::basis_alpha_0(double r4) const {
  const Vec3 p = c0_ - (hc_ * cb_ / (2.0 * sb_)) * y_;  // Y = −h / (2 sin β)
  return Screw::from_point_direction(p, x_, r4 - d_ * cb_ / sb_);
}

Screw FiniteScrewCylindroid::basis_alpha_pi(double r4) const {
  return Screw::from_point_direction(c0_, z_, r4);
}

}  // namespace screwmesh::geom
