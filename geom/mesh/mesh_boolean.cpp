// Booleans by CGAL corefinement (mesh_union.h, mesh_difference.h). Corefinement is the costliest
// CGAL header to compile (~44 s, docs/dependencies.md), so every boolean lives in this one translation unit.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "screwmesh/core/error.h"
#include "screwmesh/mesh/canonical_order.h"
#include "screwmesh/mesh/mesh_difference.h"
#include "screwmesh/mesh/mesh_union.h"

namespace screwmesh::mesh {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

SurfaceMesh to_surface_mesh(const core::TriangleMesh& m, const char* what) {
  SurfaceMesh sm;
  sm.reserve(m.vertices.size(), 3 * m.triangles.size() / 2, m.triangles.size());
  for (const auto& v : m.vertices) sm.add_vertex(K::Point_3(v.x(), v.y(), v.z()));
  for (const auto& t : m.triangles) {
    using VI = SurfaceMesh::Vertex_index;
    if (sm.add_face(VI(t[0]), VI(t[1]), VI(t[2])) == SurfaceMesh::null_face())
      throw core::Error(core::ErrorKind::internal, std::string(what) + ": input is not an oriented 2-manifold");
  }
  return sm;
}

// Where a seam of the corefinement passes within rounding of an input vertex it leaves edges of
// a few nanometres, needles and caps that vanish when a file stores floats; where two seams pass
// close to each other, edges under a micron that tools report as vertex pairs closer than 1 µm.
// Collapse every edge under 1 µm (or 1e-6 of the part's size, for a part over a metre: far below
// any printer either way) that is a tenth of its face's longest edge or less, and flip caps (an
// angle above 179.5°); the caller checks validity after, as for any mesh.
void remove_slivers(SurfaceMesh& sm) {
  if (sm.is_empty()) return;
  const auto box = CGAL::Polygon_mesh_processing::bbox(sm);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const double micron = 1e-3;  // mm
  PMP::experimental::remove_almost_degenerate_faces(sm, std::cos(179.5 * CGAL_PI / 180.0), 10.0,
                                                    std::max(micron, 1e-6 * diagonal));
}

// sm's vertices and faces as they are (collect_garbage first).
core::TriangleMesh plain(const SurfaceMesh& sm) {
  core::TriangleMesh m;
  m.vertices.reserve(sm.number_of_vertices());
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    m.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  m.triangles.reserve(sm.number_of_faces());
  for (auto f : sm.faces()) {
    std::array<std::uint32_t, 3> t{};
    int i = 0;
    for (auto v : sm.vertices_around_face(sm.halfedge(f))) t[i++] = static_cast<std::uint32_t>(v.idx());
    m.triangles.push_back(t);
  }
  return m;
}

// sm in canonical order (canonical_order.h), so that what follows it (the next corefinement,
// the sliver collapses) sees the same input whatever order CGAL's internals left.
void reorder(SurfaceMesh& sm) {
  sm.collect_garbage();  // corefinement leaves removed elements behind; indices become contiguous
  sm = to_surface_mesh(canonical_order(plain(sm)), "canonical order");
}

core::TriangleMesh to_triangle_mesh(SurfaceMesh& sm) {
  reorder(sm);
  remove_slivers(sm);
  sm.collect_garbage();
  return canonical_order(plain(sm));
}

// a ∪ b; both are consumed (corefinement modifies its inputs).
SurfaceMesh unite(SurfaceMesh& a, SurfaceMesh& b) {
  SurfaceMesh out;
  if (!PMP::corefine_and_compute_union(a, b, out))
    throw core::Error(core::ErrorKind::internal, "mesh_union: corefinement gave a non-manifold union");
  reorder(out);
  return out;
}

// The union of meshes[lo, hi) by halves, so that each corefinement sees similar sizes.
SurfaceMesh unite_range(std::vector<SurfaceMesh>& meshes, std::size_t lo, std::size_t hi) {
  if (hi - lo == 1) return std::move(meshes[lo]);
  const std::size_t mid = lo + (hi - lo) / 2;
  SurfaceMesh a = unite_range(meshes, lo, mid);
  SurfaceMesh b = unite_range(meshes, mid, hi);
  return unite(a, b);
}

SurfaceMesh unite_all(const std::vector<core::TriangleMesh>& solids, const char* what) {
  std::vector<SurfaceMesh> meshes;
  meshes.reserve(solids.size());
  for (const auto& s : solids)
    if (!s.empty()) meshes.push_back(to_surface_mesh(s, what));
  if (meshes.empty()) return {};
  return unite_range(meshes, 0, meshes.size());
}

}  // namespace

core::TriangleMesh mesh_union(const std::vector<core::TriangleMesh>& solids) {
  SurfaceMesh u = unite_all(solids, "mesh_union");
  return to_triangle_mesh(u);
}

core::TriangleMesh mesh_union(const core::TriangleMesh& a, const core::TriangleMesh& b) {
  return mesh_union(std::vector<core::TriangleMesh>{a, b});
}

core::TriangleMesh mesh_difference(const core::TriangleMesh& solid,
                                   const std::vector<core::TriangleMesh>& cutters) {
  SurfaceMesh a = to_surface_mesh(solid, "mesh_difference");
  SurfaceMesh b = unite_all(cutters, "mesh_difference");
  if (b.is_empty()) return to_triangle_mesh(a);
  SurfaceMesh out;
  if (!PMP::corefine_and_compute_difference(a, b, out))
    throw core::Error(core::ErrorKind::internal, "mesh_difference: corefinement gave a non-manifold difference");
  return to_triangle_mesh(out);
}

}  // namespace screwmesh::mesh
