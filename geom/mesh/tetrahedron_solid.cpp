#include "screwmesh/mesh/tetrahedron_solid.h"

#include <cmath>
#include <string>

#include "screwmesh/geom/input_error.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/sphere_mesh.h"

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
      throw geom::InputError("tetrahedron", "vertex " + std::to_string(i) + " is not finite");
}

}  // namespace

geom::TriangleMesh tetrahedron_solid(const std::array<geom::Vec3, 4>& p) {
  require_finite(p);
  const double six_volume = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]));
  const double l = longest_edge(p);
  if (!(std::abs(six_volume) > 6e-9 * l * l * l))
    throw geom::InputError("tetrahedron", "the four vertices are coplanar (no solid to build)");
  geom::TriangleMesh m;
  m.vertices.assign(p.begin(), p.end());
  // With (p1 − p0)·((p2 − p0)×(p3 − p0)) > 0 these faces are counter-clockwise seen from outside.
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  if (six_volume < 0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

geom::TriangleMesh tetrahedron_frame(const std::array<geom::Vec3, 4>& p, double rod_radius,
                                     double chordal_error, double node_radius_ratio) {
  require_finite(p);
  if (!(rod_radius > 0) || !(chordal_error > 0) || !(node_radius_ratio >= 1))
    throw geom::InputError("tetrahedron", "needs rod radius > 0, chordal error > 0, node ratio >= 1");
  const double node = node_radius_ratio * rod_radius;
  std::vector<geom::TriangleMesh> parts;
  for (const auto& e : kEdges) {
    if (!((p[e[1]] - p[e[0]]).norm() > 2 * node))
      throw geom::InputError("tetrahedron", "edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]) +
                                                " is not longer than two node radii");
    parts.push_back(rod_mesh(p[e[0]], p[e[1]], rod_radius, circle_segments(rod_radius, chordal_error)));
  }
  for (const auto& v : p) parts.push_back(sphere_mesh(v, node, sphere_segments(node, chordal_error)));
  return mesh_union(parts);
}

}  // namespace screwmesh::mesh
