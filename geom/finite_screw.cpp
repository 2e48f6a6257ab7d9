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
  const Quaternion q = Quaternion::from_rotation_matrix(t.rotation);  // w ≥ 0, so θ ∈ [0, π]
  const double s = q.v.norm();                                         // sin(θ/2)
  const double angle = 2.0 * std::atan2(s, q.w);
  const Vec3& xi = t.translation;
  if (angle <= kMinAngle) {
    const double len = xi.norm();
    if (len == 0.0) return {};
    return {xi / len, Vec3::Zero(), 0.0, len, ScrewKind::translation};
  }
  Vec3 n = q.v / s;
  if (q.w < 1e-14) n = canonical_half_turn_axis(n);
  const double lambda = n.dot(xi);                    // eq. (10): λ = nᵀξ
  const Vec3 xi_perp = xi - lambda * n;
  // eq. (12): ζ⊥ = ½ [cot(θ/2) I − N] N ξ = ½ (cot(θ/2) n×ξ + ξ⊥)
  const Vec3 zeta = 0.5 * ((q.w / s) * n.cross(xi) + xi_perp);
  return {n, zeta, angle, lambda, ScrewKind::screw};
}

RigidTransform FiniteScrew::to_transform() const {
  if (kind == ScrewKind::identity) return RigidTransform::identity();
  if (kind == ScrewKind::translation) return RigidTransform::translation_along(axis, translation);
  const double sh = std::sin(0.5 * angle);
  const double one_minus_cos = 2.0 * sh * sh;  // no cancellation near θ = 0
  const double sn = std::sin(angle);
  const Mat3 nn = skew(axis);
  const Mat3 nn2 = nn * nn;
  // eq. (6): T = I + (1 − cos θ) N² + sin θ N; eq. (9)/(10): ξ = −((1−cos θ)N² + sin θ N)ζ + λn
  const Mat3 k = one_minus_cos * nn2 + sn * nn;
  return {Mat3::Identity() + k, -(k * point) + translation * axis};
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
