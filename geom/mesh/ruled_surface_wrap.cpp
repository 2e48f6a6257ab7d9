// The only file that includes CGAL's 3D Alpha Wrapping.
#include "screwmesh/mesh/ruled_surface_wrap.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <cmath>

#include "length_checks.h"
#include "screwmesh/mesh/ruled_surface_mesh.h"

namespace screwmesh::mesh {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Wrap = CGAL::Surface_mesh<Point>;

core::TriangleMesh to_triangle_mesh(const Wrap& w) {
  core::TriangleMesh out;
  out.vertices.reserve(w.number_of_vertices());
  std::vector<std::uint32_t> index(w.num_vertices(), 0);
  for (const auto v : w.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(out.vertices.size());
    const Point& p = w.point(v);
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  out.triangles.reserve(w.number_of_faces());
  for (const auto f : w.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(w.halfedge(f), w)) t[k++] = index[v.idx()];
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace

core::TriangleMesh ruled_surface_wrap(const RuledSurface& s, double thickness, double chordal_error,
                                      double alpha) {
  detail::require_positive_length(thickness, "thickness");
  detail::require_positive_length(chordal_error, "chordal_error");
  detail::require_positive_length(alpha, "alpha");
  const double offset = 0.5 * thickness;
  const core::TriangleMesh surface = ruled_surface_mesh(s, chordal_error);
  std::vector<Point> points;
  points.reserve(surface.vertices.size());
  for (const auto& v : surface.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(surface.triangles.size());
  for (const auto& t : surface.triangles) faces.push_back({t[0], t[1], t[2]});

  Wrap wrap;
  CGAL::alpha_wrap_3(points, faces, alpha, offset, wrap);
  return to_triangle_mesh(wrap);
}

}  // namespace screwmesh::mesh
