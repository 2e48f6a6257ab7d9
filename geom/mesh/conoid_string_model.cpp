#include "screwmesh/mesh/conoid_string_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "length_checks.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh conoid_string_model(const RuledSurface& s, const geom::Line& nodal_line,
                                       const StringModelOptions& o) {
  if (o.generators < 1 || o.generators > 1000) throw core::InputError("generators", "must be in [1, 1000]");
  detail::require_positive_length(o.rod_radius, "rod_radius");
  detail::require_positive_length(o.chordal_error, "chordal_error");
  detail::require_length_or_automatic(o.nodal_radius, "nodal_radius");
  const double nodal_radius = o.nodal_radius > 0.0 ? o.nodal_radius : 1.6 * o.rod_radius;
  if (std::abs(nodal_radius - o.rod_radius) < 0.05 * o.rod_radius)
    throw core::InputError("nodal_radius", "must differ from rod_radius (equal crossing rods touch tangentially)");

  const geom::Vec3 origin = nodal_line.point(), axis = nodal_line.direction.normalized();
  const double scale = std::max({1.0, std::abs(s.t0), std::abs(s.t1)});
  std::vector<core::TriangleMesh> rods;
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  const int rod_sides = circle_segments(o.rod_radius, o.chordal_error, 8);
  for (int k = 0; k < o.generators; ++k) {
    // Midpoints of equal steps: never both ends of a half turn, which are one line.
    const double u = s.u0 + (s.u1 - s.u0) * (k + 0.5) / o.generators;
    const geom::Vec3 foot = s.foot(u), d = s.direction(u);
    if (std::abs(d.dot(axis)) > 1e-9) throw core::InputError("nodal_line", "a generator is not perpendicular to it");
    // The generator's crossing with the nodal line, at t = t_axis along it.
    const geom::Vec3 rel = foot - origin;
    const double t_axis = -rel.dot(d);
    const geom::Vec3 cross = foot + t_axis * d;
    if ((cross - origin - axis.dot(cross - origin) * axis).norm() > 1e-7 * (scale + rel.norm()))
      throw core::InputError("nodal_line", "a generator does not meet it");
    if (!(s.t0 < t_axis - nodal_radius && s.t1 > t_axis + nodal_radius))
      throw core::InputError("t", "the generator rods must reach across the nodal rod (t0 < 0 < t1 by more than its radius)");
    z_min = std::min(z_min, axis.dot(cross - origin));
    z_max = std::max(z_max, axis.dot(cross - origin));
    // Distinct phases keep the prisms' edges from lining up where rods cross.
    rods.push_back(rod_mesh(s.point(u, s.t0), s.point(u, s.t1), o.rod_radius, rod_sides, 0.2 + 0.7548 * k));
  }
  const geom::Vec3 a = origin + (z_min - nodal_radius) * axis, b = origin + (z_max + nodal_radius) * axis;
  rods.push_back(rod_mesh(a, b, nodal_radius, circle_segments(nodal_radius, o.chordal_error, 8), 0.1));
  return mesh_union(rods);
}

}  // namespace screwmesh::mesh
