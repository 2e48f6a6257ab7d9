#include "screwmesh/mesh/conoid_solid.h"

#include <cmath>

#include "length_checks.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/conoid_slab.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh conoid_solid(const RuledSurface& s, const geom::Line& nodal_line,
                                const SolidOptions& o) {
  detail::require_positive_length(o.thickness, "thickness");
  detail::require_positive_length(o.chordal_error, "chordal_error");
  detail::require_length_or_automatic(o.hub_radius, "hub_radius");
  const double hub_radius = o.hub_radius > 0.0 ? o.hub_radius : 2.0 * o.thickness;
  // The slab starts well inside the hub's prism (inscribed radius ≥ hub_radius (1 − chordal_error
  // / hub_radius)), so its inner walls are enclosed with a margin far above rounding.
  const double inner_radius = 0.75 * hub_radius;
  ConoidSlab slab = conoid_slab(s, nodal_line, o.thickness, o.chordal_error, inner_radius, hub_radius);
  if (!slab.needs_hub) return std::move(slab.mesh);

  // The hub overhangs the heights it must cover by a fraction of the thickness that matches no
  // height of the slab (whose ridge tops are at z ± thickness/2 exactly), so its caps cut the slab
  // transversally or not at all.
  const double margin = 0.137 * o.thickness;
  const geom::Line axis = geom::Line::from_point_direction(nodal_line.point(), nodal_line.direction);
  const geom::Vec3 a = axis.point_at(slab.hub_z_min - margin), b = axis.point_at(slab.hub_z_max + margin);
  const int sides = circle_segments(hub_radius, std::min(o.chordal_error, 0.05 * hub_radius), 12);
  // An odd phase keeps the prism's edges off the generators' rays.
  const core::TriangleMesh hub = rod_mesh(a, b, hub_radius, sides, 0.3183);
  if (slab.mesh.empty()) return hub;
  return mesh_union(hub, slab.mesh);
}

}  // namespace screwmesh::mesh
