// The CGAL side of mesh validity and collision queries (exact predicates, Epick kernel).
// Kept to one translation unit: each CGAL TU costs ~18 s to compile (docs/dependencies.md).
#include "cgal_queries.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <vector>
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Face = SurfaceMesh::Face_index;
namespace PMP = CGAL::Polygon_mesh_processing;

Point to_point(const geom::Vec3& v) { return {v.x(), v.y(), v.z()}; }

bool repeats_index(const std::array<std::uint32_t, 3>& t) {
  return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
}

// Direct construction; false when Surface_mesh refuses a face (non-manifold input).
bool build_direct(const core::TriangleMesh& mesh, SurfaceMesh& out) {
  out.reserve(mesh.vertices.size(), 3 * mesh.triangles.size() / 2, mesh.triangles.size());
  for (const auto& v : mesh.vertices) out.add_vertex(to_point(v));
  for (const auto& t : mesh.triangles) {
    if (repeats_index(t)) continue;
    using VI = SurfaceMesh::Vertex_index;
    if (out.add_face(VI(t[0]), VI(t[1]), VI(t[2])) == SurfaceMesh::null_face()) return false;
  }
  return true;
}

// Soup construction: orient_polygon_soup splits non-manifold vertices, so any triangle soup
// becomes a (possibly multi-component) manifold mesh with the same geometry.
SurfaceMesh build_from_soup(const core::TriangleMesh& mesh) {
  std::vector<Point> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) points.push_back(to_point(v));
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    if (!repeats_index(t)) faces.push_back({t[0], t[1], t[2]});
  PMP::orient_polygon_soup(points, faces);
  SurfaceMesh out;
  PMP::polygon_soup_to_polygon_mesh(points, faces, out);
  return out;
}

SurfaceMesh build(const core::TriangleMesh& mesh, bool combinatorial_manifold) {
  SurfaceMesh sm;
  if (combinatorial_manifold && build_direct(mesh, sm)) return sm;
  return build_from_soup(mesh);
}

// An output iterator for PMP::self_intersections that stops at the first pair of distinct faces
// (CGAL reports each degenerate face f as the pair (f, f) before any true intersection).
struct FoundIntersection {};
struct StopAtDistinctPair {
  using iterator_category = std::output_iterator_tag;
  using value_type = void;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = void;
  StopAtDistinctPair& operator*() { return *this; }
  StopAtDistinctPair& operator++() { return *this; }
  StopAtDistinctPair operator++(int) { return *this; }
  StopAtDistinctPair& operator=(const std::pair<Face, Face>& p) {
    if (p.first != p.second) throw FoundIntersection{};
    return *this;
  }
};

bool has_collinear_face(const SurfaceMesh& sm) {
  for (Face f : sm.faces()) {
    auto h = sm.halfedge(f);
    if (CGAL::collinear(sm.point(sm.source(h)), sm.point(sm.target(h)),
                        sm.point(sm.target(sm.next(h)))))
      return true;
  }
  return false;
}

}  // namespace

std::size_t count_collinear_faces(const core::TriangleMesh& mesh) {
  std::size_t n = 0;
  for (const auto& t : mesh.triangles)
    if (CGAL::collinear(to_point(mesh.vertices[t[0]]), to_point(mesh.vertices[t[1]]),
                        to_point(mesh.vertices[t[2]])))
      ++n;
  return n;
}

bool self_intersects(const core::TriangleMesh& mesh, bool combinatorial_manifold) {
  const SurfaceMesh sm = build(mesh, combinatorial_manifold);
  if (!has_collinear_face(sm)) return PMP::does_self_intersect(sm);
  try {
    PMP::self_intersections(sm, StopAtDistinctPair{});
  } catch (const FoundIntersection&) {
    return true;
  }
  return false;
}

bool bounds_a_volume(const core::TriangleMesh& mesh) {
  SurfaceMesh sm;
  if (!build_direct(mesh, sm) || !CGAL::is_closed(sm) || !PMP::does_bound_a_volume(sm)) return false;
  // does_bound_a_volume accepts a lone shell of either orientation; orient_to_bound_a_volume
  // knows the outward one (nesting levels alternate): the mesh is outward iff it changes nothing.
  SurfaceMesh oriented = sm;
  PMP::orient_to_bound_a_volume(oriented);
  for (Face f : sm.faces()) {
    const auto h = sm.halfedge(f), g = oriented.halfedge(f);
    const auto a = sm.source(h), b = sm.target(h);
    auto k = g;
    while (oriented.source(k) != a) k = oriented.next(k);
    if (oriented.target(k) != b) return false;
  }
  return true;
}

std::vector<std::array<int, 2>> intersecting_pairs(const std::vector<core::TriangleMesh>& solids) {
  const int n = static_cast<int>(solids.size());
  std::vector<SurfaceMesh> meshes(n);
  std::vector<char> ok(n);
  std::vector<CGAL::Bbox_3> boxes(n);
  for (int i = 0; i < n; ++i) {
    ok[i] = build_direct(solids[i], meshes[i]) && CGAL::is_closed(meshes[i]);
    if (ok[i]) boxes[i] = PMP::bbox(meshes[i]);
  }
  const auto volumes = CGAL::parameters::do_overlap_test_of_bounded_sides(true);
  std::vector<std::array<int, 2>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      // A non-solid is never cleared: a collision test must not miss one.
      const bool hit = !ok[i] || !ok[j] ||
                       (CGAL::do_overlap(boxes[i], boxes[j]) && PMP::do_intersect(meshes[i], meshes[j], volumes, volumes));
      if (hit) pairs.push_back({i, j});
    }
  return pairs;
}

}  // namespace screwmesh::mesh::detail
