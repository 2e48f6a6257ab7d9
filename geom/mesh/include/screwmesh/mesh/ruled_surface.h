#pragma once
// RuledSurface: a surface swept by a one-parameter family of lines (generators), the input of every
// cylindroid tessellation. Both cylindroids of the project are ruled cubics; this type knows
// nothing of either, only of lines.
#include <functional>

#include "screwmesh/geom/line.h"
#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::mesh {

// S(u, t) = frame(g(u).point() + t g(u).direction), u ∈ [u0, u1], t ∈ [t0, t1].
// g(u) is the generator at parameter u in the surface's own frame; t is the signed distance (length
// unit) along it from its foot point ζ⊥ = g(u).point(), as in Ramahi-Tokad eq. (38)
// FSC(α, t) = ζ⊥(α) + t n(α). frame places the surface in the world. g must be continuous on
// [u0, u1]; it may turn arbitrarily fast there (the sampling adapts to it).
struct RuledSurface {
  std::function<geom::Line(double)> generator;
  double u0 = 0.0, u1 = 1.0;  // generator parameter range, u0 < u1
  double t0 = -1.0, t1 = 1.0;  // range along each generator (length unit), t0 < t1
  geom::RigidTransform frame;  // surface frame → world

  // The world point at (u, t).
  geom::Vec3 point(double u, double t) const {
    const geom::Line g = generator(u);
    return frame.apply_point(g.point() + t * g.direction);
  }
  // The generator at u in world coordinates, its foot point kept as the origin of t.
  geom::Vec3 foot(double u) const { return frame.apply_point(generator(u).point()); }
  geom::Vec3 direction(double u) const { return frame.apply_vector(generator(u).direction); }
};

}  // namespace screwmesh::mesh
