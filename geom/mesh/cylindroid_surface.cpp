#include "screwmesh/mesh/cylindroid_surface.h"

#include <cmath>

#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

RuledSurface cylindroid_surface(const geom::RigidTransform& principal_frame, double half_length,
                                double theta0, double theta1, double t0, double t1) {
  if (!std::isfinite(half_length) || half_length < 0.0)
    throw core::InputError("half_length", "must be a finite length >= 0");
  if (!std::isfinite(theta0) || !std::isfinite(theta1) || !(theta0 < theta1))
    throw core::InputError("theta", "must be a finite range with theta0 < theta1");
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t0 < t1))
    throw core::InputError("t", "must be a finite range with t0 < t1");
  RuledSurface s;
  // Plücker's conoid z = A sin 2θ: every generator meets the nodal line (Z) at right angles, so its
  // foot point from the centre is its point on the nodal line and t is measured from there.
  s.generator = [half_length](double theta) {
    const geom::Vec3 d(std::cos(theta), std::sin(theta), 0.0);
    return geom::Line{d, geom::Vec3(0.0, 0.0, half_length * std::sin(2.0 * theta)).cross(d)};
  };
  s.u0 = theta0;
  s.u1 = theta1;
  s.t0 = t0;
  s.t1 = t1;
  s.frame = principal_frame;
  return s;
}

RuledSurface finite_screw_cylindroid_surface(const geom::FiniteScrewCylindroid& c, double alpha0,
                                             double alpha1, double t0, double t1) {
  if (!std::isfinite(alpha0) || !std::isfinite(alpha1) || !(alpha0 < alpha1))
    throw core::InputError("alpha", "must be a finite range with alpha0 < alpha1");
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t0 < t1))
    throw core::InputError("t", "must be a finite range with t0 < t1");
  // With the frame's origin on the nodal line, the foot of every generator from it is where the
  // generator meets the nodal line (they meet at right angles), so t counts from there as eq. (38)
  // does. The centre is that origin; the lines are given relative to it (c is copied).
  const geom::Vec3 centre = c.centre();
  RuledSurface s;
  s.generator = [c, centre](double alpha) {
    return geom::Line::from_point_direction(c.nodal_point(alpha) - centre, c.direction(alpha));
  };
  s.u0 = alpha0;
  s.u1 = alpha1;
  s.t0 = t0;
  s.t1 = t1;
  s.frame = {geom::Mat3::Identity(), centre};
  return s;
}

}  // namespace screwmesh::mesh
