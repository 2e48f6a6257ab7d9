// Bennett link parts: lathed joints, rods and knee balls inside the layout's pieces, fused by one
// corefinement union a link.
#include "screwmesh/mesh/bennett_link_parts.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "screwmesh/geom/link_clearance.h"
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

// At joint i: the boss, its pin through the mate's ring and the head beyond, as one profile
// turned about axis i from the boss centre toward the mate. Every radius is a vertex radius, so
// the polygons lie inside the layout's cylinders.
core::TriangleMesh pin_boss(const geom::LinkLayout& l, int i, double chordal_error) {
  const geom::LinkSizes& z = l.sizes;
  const int s = l.design.pin_side[i];
  const Vec3 u = l.axes[i].direction;
  const double w = z.boss_width, g = z.axial_clearance, h = 0.5 * (g + w);
  const double head_start = h + 0.5 * g + w + g, head_end = head_start + z.head_length;
  const int n = circle_segments(z.boss_radius, chordal_error, 12);
  return lathe_mesh(l.centre[i] + s * h * u, -s * u,
                    {{0, -0.5 * w}, {z.boss_radius, -0.5 * w}, {z.boss_radius, 0.5 * w}, {z.pin_radius, 0.5 * w},
                     {z.pin_radius, head_start}, {z.head_radius, head_start}, {z.head_radius, head_end}, {0, head_end}},
                    n);
}

// At joint i+1: the ring. Its hole polygon circumscribes the circle of radius pin + clearance, so
// the inscribed pin polygon keeps the full clearance at every angle.
core::TriangleMesh ring(const geom::LinkLayout& l, int i, double chordal_error) {
  const geom::LinkSizes& z = l.sizes;
  const int j = (i + 1) % 4;
  const Vec3 u = l.axes[j].direction;
  const double w = z.boss_width, h = 0.5 * (z.axial_clearance + w);
  const int n = std::max(circle_segments(z.boss_radius, chordal_error, 12), circle_segments(z.hole_radius, chordal_error, 12));
  const double hole_vertex = z.hole_radius / std::cos(M_PI / n);
  return lathe_mesh(l.centre[j] - l.design.pin_side[j] * h * u, u,
                    {{hole_vertex, -0.5 * w}, {z.boss_radius, -0.5 * w}, {z.boss_radius, 0.5 * w}, {hole_vertex, 0.5 * w}}, n);
}

// The bar's rods, each running on past its knees by kKneeRun bar radii so that consecutive rods
// overlap there; the rim of the run-on end stays within the knee ball of the layout
// (√(0.45² + 1) = 1.097 < 1.12 bar radii), so the rods lie inside the layout's pieces.
// Balls at the knees would round them, but their latitude rings and the rods' caps give CGAL
// 5.5's corefinement near-coplanar faces it can crash on.
constexpr double kKneeRun = 0.45;

std::vector<core::TriangleMesh> bar_rods(const geom::LinkLayout& l, int i, double chordal_error) {
  const auto& bar = l.bar[i];
  const double r = l.sizes.bar_radius;
  const int n = circle_segments(r, chordal_error, 8);
  std::vector<core::TriangleMesh> rods;
  double phase = kBarPhase;  // each rod turned its own way: two rods may be parallel
  for (std::size_t k = 0; k + 1 < bar.size(); ++k) {
    const Vec3 a = bar[k], b = k + 2 == bar.size() ? l.bar_end[i] : bar[k + 1];
    const Vec3 dir = (b - a).normalized();
    const Vec3 from = k > 0 ? Vec3(a - kKneeRun * r * dir) : a;
    const Vec3 to = k + 2 < bar.size() ? Vec3(b + kKneeRun * r * dir) : b;
    rods.push_back(rod_mesh(from, to, r, n, phase));
    phase += 0.4142;
  }
  return rods;
}

// One solid at a time along the bar, then the joints: each corefinement meets one new solid.
core::TriangleMesh build_link(const geom::LinkLayout& l, int i, double chordal_error) {
  const auto rods = bar_rods(l, i, chordal_error);
  core::TriangleMesh link = rods.front();
  for (std::size_t k = 1; k < rods.size(); ++k) link = mesh_union(link, rods[k]);
  link = mesh_union(link, pin_boss(l, i, chordal_error));
  return mesh_union(link, ring(l, i, chordal_error));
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
