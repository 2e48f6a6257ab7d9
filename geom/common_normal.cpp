#include "screwmesh/geom/common_normal.h"

namespace screwmesh::geom {

namespace {
// Parallel (or antiparallel) lines: any point of a has a perpendicular to b; take it from a's foot.
CommonNormal parallel_normal(const Line& a, const Line& b, double cos_angle) {
  const Vec3 pa = a.point();
  const Vec3 pb = b.project(pa);
  Vec3 r = pb - pa;
  r -= a.direction.dot(r) * a.direction;  // b may be off parallel by up to the tolerance
  const double d = r.norm();
  const double scale = std::max(pa.norm(), pb.norm());
  const bool coincident = d <= 1e-14 * scale || d == 0.0;
  const Vec3 n = coincident ? any_perpendicular(a.direction) : Vec3(r / d);
  const double theta = cos_angle >= 0.0 ? 0.0 : M_PI;
  return {pa, coincident ? pa : pb, Line{n, pa.cross(n)}, {theta, coincident ? 0.0 : d}, true};
}
}  // namespace

CommonNormal common_normal(const Line& a, const Line& b, double parallel_tol) {
  const Vec3 c = a.direction.cross(b.direction);  // |c| = sin θ
  const double sin_angle = c.norm();
  const double cos_angle = a.direction.dot(b.direction);
  if (sin_angle <= parallel_tol) return parallel_normal(a, b, cos_angle);
  const Vec3 n = c / sin_angle;
  const Vec3 pa = a.point(), pb = b.point();
  const Vec3 r = pb - pa;
  // LINENORM: foot_a = pa + t_a a, foot_b = pb + t_b b with foot_b − foot_a ∥ n.
  const double ta = r.cross(b.direction).dot(n) / sin_angle;
  const double tb = r.cross(a.direction).dot(n) / sin_angle;
  const Vec3 fa = pa + ta * a.direction;
  const Vec3 fb = pb + tb * b.direction;
  // ANGDIST: θ from atan2 (no loss near 0 or π, unlike arccos of the dot product).
  const DualNumber angle(std::atan2(sin_angle, cos_angle), r.dot(n));
  return {fa, fb, Line{n, fa.cross(n)}, angle, false};
}

}  // namespace screwmesh::geom
