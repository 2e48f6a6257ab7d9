#include "screwmesh/geom/screw_frame.h"

namespace screwmesh::geom {

ScrewFrame screw_frame(const Line& s, const Line& l, double parallel_tol) {
  const CommonNormal cn = common_normal(s, l, parallel_tol);
  const Vec3& c = cn.foot_a;
  const Vec3 u = cn.normal.direction.cross(s.direction);  // unit: n ⟂ s
  return {c, Line{u, c.cross(u)}, cn.normal, s, cn.angle};
}

RigidTransform ScrewFrame::to_world() const {
  Mat3 r;
  r << v.direction, n.direction, s.direction;
  return {r, origin};
}

}  // namespace screwmesh::geom
