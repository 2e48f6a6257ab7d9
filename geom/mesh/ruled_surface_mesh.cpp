#include "screwmesh/mesh/ruled_surface_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh ruled_surface_mesh(const RuledSurface& s, const RuledSurfaceSampling& sampling) {
  const std::size_t nu = sampling.u.size(), nt = sampling.t.size();
  core::TriangleMesh mesh;
  if (nu < 2 || nt < 2) return mesh;
  mesh.vertices.resize(nu * nt);
  for (std::size_t i = 0; i < nu; ++i) {
    // One generator call per row; the row itself is exact arithmetic on the line.
    const geom::Line g = s.generator(sampling.u[i]);
    const geom::Vec3 foot = s.frame.apply_point(g.point());
    const geom::Vec3 dir = s.frame.apply_vector(g.direction);
    geom::Vec3* row = mesh.vertices.data() + i * nt;
    for (std::size_t j = 0; j < nt; ++j) row[j] = foot + sampling.t[j] * dir;
  }
  mesh.triangles.resize(2 * (nu - 1) * (nt - 1));
  auto* tri = mesh.triangles.data();
  for (std::size_t i = 0; i + 1 < nu; ++i) {
    const auto r0 = static_cast<std::uint32_t>(i * nt), r1 = static_cast<std::uint32_t>((i + 1) * nt);
    for (std::uint32_t j = 0; j + 1 < nt; ++j) {
      *tri++ = {r0 + j, r1 + j, r1 + j + 1};
      *tri++ = {r0 + j, r1 + j + 1, r0 + j + 1};
    }
  }
  return mesh;
}

core::TriangleMesh ruled_surface_mesh(const RuledSurface& s, double chordal_error) {
  return ruled_surface_mesh(s, sample_ruled_surface(s, chordal_error));
}

}  // namespace screwmesh::mesh
