// Bennett link parts: lathed joints, rods and knee balls inside the layout's pieces, fused by one
// corefinement union a link.
#include "screwmesh/mesh/bennett_link_parts.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "screwmesh/geom/link_clearance.h"
#include "screwmesh/geom/link_solid.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/lathe_mesh.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/transform_mesh.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

// Bar rings start off the bosses' reference direction (no coincident vertex rays).
constexpr double kBarPhase = 0.3137;

// A turned profile of link_solid as a mesh of n segments. Every radius is a vertex radius, so the
// polygons lie inside the layout's cylinders, but a bore's: its polygon circumscribes the circle of
// radius pin + clearance, so that the inscribed pin polygon keeps the full clearance at every angle.
core::TriangleMesh turned(const geom::RevolvedProfile& p, int n) {
  std::vector<std::array<double, 2>> rz;
  for (const geom::ProfilePoint& q : p.points) rz.push_back({q.bore ? q.r / std::cos(M_PI / n) : q.r, q.z});
  return lathe_mesh(p.origin, p.axis, rz, n);
}

// The bar's rods (link_solid's, overlapping at the knees). Balls at the knees would round them,
// but their latitude rings and the rods' caps give CGAL 5.5's corefinement near-coplanar faces it
// can crash on.
std::vector<core::TriangleMesh> bar_rods(const geom::LinkLayout& l, const geom::ExactSolid& s, double chordal_error) {
  const int n = circle_segments(l.sizes.bar_radius, chordal_error, 8);
  std::vector<core::TriangleMesh> rods;
  double phase = kBarPhase;  // each rod turned its own way: two rods may be parallel
  for (const geom::RoundRod& rod : s.rods) {
    rods.push_back(rod_mesh(rod.from, rod.to, rod.radius, n, phase));
    phase += 0.4142;
  }
  return rods;
}

// One solid at a time along the bar, then the joints: each corefinement meets one new solid.
core::TriangleMesh build_link(const geom::LinkLayout& l, int i, double chordal_error) {
  const geom::ExactSolid s = geom::link_solid(l, i);
  const geom::LinkSizes& z = l.sizes;
  const auto rods = bar_rods(l, s, chordal_error);
  core::TriangleMesh link = rods.front();
  for (std::size_t k = 1; k < rods.size(); ++k) link = mesh_union(link, rods[k]);
  link = mesh_union(link, turned(s.lathes[0], circle_segments(z.boss_radius, chordal_error, 12)));
  const int ring_n = std::max(circle_segments(z.boss_radius, chordal_error, 12), circle_segments(z.hole_radius, chordal_error, 12));
  return mesh_union(link, turned(s.lathes[1], ring_n));
}

}  // namespace

BennettLinkParts bennett_link_parts(const geom::LinkLayout& layout, double chordal_error) {
  BennettLinkParts parts;
  parts.layout = layout;
  const double e = chordal_error > 0 ? chordal_error : 0.05;
  for (int i = 0; i < 4; ++i) parts.links[i] = build_link(layout, i, e);
  return parts;
}

BennettLinkParts bennett_link_parts(const std::array<geom::Line, 4>& axes, const geom::LinkSizeOptions& sizes,
                                    double chordal_error) {
  const geom::LinkSizes z = geom::size_links(geom::link_lengths(axes), sizes);
  return bennett_link_parts(geom::link_layout(axes, z, geom::LinkDesign{}), chordal_error);
}

geom::RigidTransform link_motion(const BennettLinkParts& parts, int link, const std::array<geom::Line, 4>& axes) {
  return geom::link_motion(parts.layout.axes, link, axes);
}

std::array<core::TriangleMesh, 4> posed_links(const BennettLinkParts& parts, const std::array<geom::Line, 4>& axes) {
  std::array<core::TriangleMesh, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = transform_mesh(parts.links[i], link_motion(parts, i, axes));
  return out;
}

}  // namespace screwmesh::mesh
