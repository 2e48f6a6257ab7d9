#include "screwmesh/geom/screw_composition.h"

namespace screwmesh::geom {

FiniteScrew compose(const FiniteScrew& a, const FiniteScrew& b) {
  return FiniteScrew::from_transform(b.to_transform() * a.to_transform());
}

FiniteScrew relative_screw(const RigidTransform& a, const RigidTransform& b) {
  return FiniteScrew::from_transform(b * a.inverse());
}

DualVector half_tangent_screw(const FiniteScrew& s) {
  switch (s.kind) {
    case ScrewKind::identity: return {};
    case ScrewKind::translation: return {Vec3::Zero(), 0.5 * s.translation * s.axis};
    case ScrewKind::screw: break;
  }
  return s.half_tangent() * DualVector::from_line(s.axis_line());
}

FiniteScrew finite_screw_from_half_tangent(const DualVector& k) {
  const double t = k.re.norm();  // tan(θ/2)
  const double angle = 2.0 * std::atan(t);
  if (angle <= FiniteScrew::kMinAngle) {
    const double len = 2.0 * k.du.norm();
    if (len == 0.0) return {};
    return {k.du.normalized(), Vec3::Zero(), 0.0, len, ScrewKind::translation};
  }
  const Line axis = k.axis();
  // the dual part of tan(θ̂/2) is (λ/2)(1 + tan²(θ/2)), and s·s⁰ = tan(θ/2) times it
  const double lambda = 2.0 * k.re.dot(k.du) / (t * (1.0 + t * t));
  return {axis.direction, axis.point(), angle, lambda, ScrewKind::screw};
}

DualVector compose_half_tangent(const DualVector& a, const DualVector& b) {
  return inverse(DualNumber(1.0) - b.dot(a)) * (b + a + b.cross(a));
}

}  // namespace screwmesh::geom
