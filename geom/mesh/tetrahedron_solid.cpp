#include "screwmesh/mesh/tetrahedron_solid.h"

#include <cmath>
#include <string>

#include "length_checks.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/sphere_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

double longest_edge(const std::array<geom::Vec3, 4>& p) {
  double l = 0;
  for (const auto& e : kEdges) l = std::max(l, (p[e[1]] - p[e[0]]).norm());
  return l;
}

void require_finite(const std::array<geom::Vec3, 4>& p) {
  for (int i = 0; i < 4; ++i)
    if (!p[i].allFinite())
      throw core::InputError(core::element("vertices", std::size_t(i)), "not a finite point");
}

// The Bennett tetrahedron is symmetric under a half turn, so its rods and nodes would line up
// with one another's facets and meridian planes: degenerate contacts that a corefinement resolves
// exactly but that rounding its result to doubles turns into self-intersections (seen at 50 mm
// and 100 mm). Phases by an irrational step and poles away from the rods put every seam in
// general position.
constexpr double kGenericPhase = 0.6180339887498949;  // rad

// A node's poles on the axis opposite the mean direction of its three rods, off any symmetry
// plane by a generic tilt, so that no rod meets a pole's fan of needle triangles.
geom::Vec3 node_pole(const std::array<geom::Vec3, 4>& p, int i) {
  geom::Vec3 mean = geom::Vec3::Zero();
  for (int j = 0; j < 4; ++j)
    if (j != i) mean += (p[j] - p[i]).normalized();
  const geom::Vec3 away = mean.norm() > 1e-9 ? geom::Vec3(-mean.normalized()) : geom::Vec3::UnitZ();
  return (away + 0.1732050807568877 * geom::any_perpendicular(away)).normalized();
}

}  // namespace

core::TriangleMesh tetrahedron_solid(const std::array<geom::Vec3, 4>& p) {
  require_finite(p);
  const double six_volume = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]));
  const double l = longest_edge(p);
  if (!(std::abs(six_volume) > 6e-9 * l * l * l))
    throw core::InputError("vertices", "the four vertices are coplanar (no solid to build)");
  core::TriangleMesh m;
  m.vertices.assign(p.begin(), p.end());
  // With (p1 − p0)·((p2 − p0)×(p3 − p0)) > 0 these faces are counter-clockwise seen from outside.
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  if (six_volume < 0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

// Points within r of both rod axes lie within r / sin(φ/2) of the vertex. Outside the node the
// rods would meet at a grazing angle (needle triangles, tunnels, rounding-born
// self-intersections); inside they are hidden, and the union's only seams are the transversal
// rod-sphere circles. 1.15 leaves room for the tessellation's facets.
double tetrahedron_node_radius(const std::array<geom::Vec3, 4>& p, int i, double r, double ratio) {
  double widest_overlap = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      if (a == i || b == i) continue;
      const geom::Vec3 u = (p[a] - p[i]).normalized(), v = (p[b] - p[i]).normalized();
      const double half_sin = 0.5 * (u - v).norm();  // sin(φ/2)
      widest_overlap = std::max(widest_overlap, r / std::max(half_sin, 1e-300));
    }
  return std::max(ratio * r, 1.15 * widest_overlap);
}

core::TriangleMesh tetrahedron_frame(const std::array<geom::Vec3, 4>& p, double rod_radius,
                                     double chordal_error, double node_radius_ratio) {
  require_finite(p);
  detail::require_positive_length(rod_radius, "rod_radius");
  detail::require_positive_length(chordal_error, "chordal_error");
  if (!(node_radius_ratio >= 1)) throw core::InputError("node_radius_ratio", "must be at least 1");
  std::array<double, 4> node;
  for (int i = 0; i < 4; ++i) node[i] = tetrahedron_node_radius(p, i, rod_radius, node_radius_ratio);
  std::vector<core::TriangleMesh> parts;
  for (int k = 0; k < 6; ++k) {
    const int a = kEdges[k][0], b = kEdges[k][1];
    const geom::Vec3 u = (p[b] - p[a]).normalized();
    if (!((p[b] - p[a]).norm() > node[a] + node[b]))
      throw core::InputError("rod_radius", "edge " + std::to_string(a) + "-" + std::to_string(b) +
                                               " is not longer than the radii of its two nodes");
    // Each rod ends inside its nodes, half a node radius from the vertex (its end disc, within
    // 0.9 node radii, stays inside), so that no two rod ends touch; phases differ from rod to rod.
    parts.push_back(rod_mesh(p[a] + 0.5 * node[a] * u, p[b] - 0.5 * node[b] * u, rod_radius,
                             circle_segments(rod_radius, chordal_error), kGenericPhase * (k + 1)));
  }
  for (int i = 0; i < 4; ++i)
    parts.push_back(sphere_mesh(p[i], node[i], sphere_segments(node[i], chordal_error), node_pole(p, i),
                                kGenericPhase * (i + 7)));
  return mesh_union(parts);
}

}  // namespace screwmesh::mesh
