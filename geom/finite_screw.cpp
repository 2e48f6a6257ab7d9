#include "screwmesh/geom/finite_screw.h"

#include "screwmesh/geom/quaternion.h"

namespace screwmesh::geom {

namespace {
// At a half turn n and −n give the same rotation: pick the sign deterministically.
Vec3 canonical_half_turn_axis(const Vec3& n) {
  Eigen::Index i = 0;
  n.cwiseAbs().maxCoeff(&i);
  return n[i] < 0.0 ? Vec3(-n) : n;
}

// atan2(s, c) for s, c ≥ 0, not both 0: atan of the smaller over the larger, blended rather than
// selected so that no jump depends on the data (random rotations would mispredict it half the
// time). The C library's atan2 costs twice as much in this place.
double half_angle(double s, double c) {
  const double a = std::atan(std::min(s, c) / std::max(s, c));
  const double above = s > c;
  return above * (M_PI_2 - a) + (1.0 - above) * a;
}

}  // namespace

FiniteScrew FiniteScrew::from_axis(const Line& axis, double angle, double slide) {
  double a = std::remainder(angle, 2.0 * M_PI);  // in [−π, π]
  Vec3 n = axis.direction;
  if (a < 0.0) { a = -a; n = -n; slide = -slide; }
  if (a <= kMinAngle) {
    if (slide == 0.0) return {};
    const Vec3 dir = slide > 0 ? n : Vec3(-n);
    return {dir, Vec3::Zero(), 0.0, std::abs(slide), ScrewKind::translation};
  }
  return {n, axis.point(), a, slide, ScrewKind::screw};
}

FiniteScrew FiniteScrew::from_transform(const RigidTransform& t) {
  // Only ratios of the quaternion's parts are needed, so it is never normalized: with
  // q ∝ (cos θ/2, sin θ/2 n), n = v/|v| and cot(θ/2) = w/|v|. One sqrt, one division.
  const Quaternion q = Quaternion::scaled_from_rotation_matrix(t.rotation);  // w ≥ 0: θ ∈ [0, π]
  const double s = q.v.norm();                                               // ∝ sin(θ/2)
  const double angle = 2.0 * half_angle(s, q.w);
  const Vec3& xi = t.translation;
  if (angle <= kMinAngle) {
    const double len = xi.norm();
    if (len == 0.0) return {};
    return {xi / len, Vec3::Zero(), 0.0, len, ScrewKind::translation};
  }
  const double inv_s = 1.0 / s;
  const double cot_half = q.w * inv_s;
  Vec3 n = q.v * inv_s;
  if (cot_half < 1e-14) n = canonical_half_turn_axis(n);
  const double lambda = n.dot(xi);                    // eq. (10): λ = nᵀξ
  // eq. (12): ζ⊥ = ½ [cot(θ/2) I − N] N ξ = ½ (cot(θ/2) n×ξ + ξ⊥), ξ⊥ = ξ − λn
  const Vec3 zeta = 0.5 * (cot_half * n.cross(xi) + xi - lambda * n);
  return {n, zeta, angle, lambda, ScrewKind::screw};
}

RigidTransform FiniteScrew::to_transform() const {
  if (kind == ScrewKind::identity) return RigidTransform::identity();
  if (kind == ScrewKind::translation) return RigidTransform::translation_along(axis, translation);
  // eq. (6) with N² = n nᵀ − I: T = I + sin θ N + (1 − cos θ)(n nᵀ − I), written out entry by entry
  // (no skew matrices, no matrix products). 1 − cos θ = 2 sin²(θ/2) keeps the digits near θ = 0.
  const double sh = std::sin(0.5 * angle), ch = std::cos(0.5 * angle);
  const double vers = 2.0 * sh * sh;  // 1 − cos θ
  const double sn = 2.0 * sh * ch;    // sin θ
  const double x = axis.x(), y = axis.y(), z = axis.z();
  const double vx = vers * x, vy = vers * y, vz = vers * z;
  const double sx = sn * x, sy = sn * y, sz = sn * z;
  Mat3 r;
  r << 1.0 + vx * x - vers, vx * y - sz, vx * z + sy,
       vx * y + sz, 1.0 + vy * y - vers, vy * z - sx,
       vx * z - sy, vy * z + sx, 1.0 + vz * z - vers;
  // eqs. (9)/(10): ξ = −((1 − cos θ)N² + sin θ N) ζ + λ n
  //                  = (1 − cos θ)(ζ − (n·ζ) n) − sin θ n×ζ + λ n   (ζ any point of the axis)
  const Vec3 xi = vers * (point - axis.dot(point) * axis) - sn * axis.cross(point) + translation * axis;
  return {r, xi};
}

double FiniteScrew::pitch() const {
  switch (kind) {
    case ScrewKind::identity: return std::numeric_limits<double>::quiet_NaN();
    case ScrewKind::translation: return std::numeric_limits<double>::infinity();
    case ScrewKind::screw: break;
  }
  return translation / angle;
}

double FiniteScrew::parkin_pitch() const {
  if (kind != ScrewKind::screw) return pitch();
  // λ / (2 tan(θ/2)) = λ cos(θ/2) / (2 sin(θ/2)): exactly 0 at θ = π.
  return translation * std::cos(0.5 * angle) / (2.0 * std::sin(0.5 * angle));
}

DualVector FiniteScrew::rodrigues_screw() const {
  const double k = std::tan(0.5 * angle);
  return {k * axis, k * point.cross(axis) + 0.5 * translation * axis};
}

DualNumber FiniteScrew::half_tangent() const {
  return tan(DualNumber(0.5 * angle, 0.5 * translation));
}

}  // namespace screwmesh::geom
