#include "screwmesh/mesh/canonical_order.h"

#include <algorithm>
#include <numeric>
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

core::TriangleMesh canonical_order(const core::TriangleMesh& mesh) {
  const std::size_t nv = mesh.vertices.size();
  std::vector<std::uint32_t> order(nv);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const geom::Vec3 &p = mesh.vertices[a], &q = mesh.vertices[b];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  });
  core::TriangleMesh out;
  out.vertices.reserve(nv);
  std::vector<std::uint32_t> new_index(nv);
  for (std::uint32_t i = 0; i < nv; ++i) {
    new_index[order[i]] = i;
    out.vertices.push_back(mesh.vertices[order[i]]);
  }
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    std::array<std::uint32_t, 3> u{new_index.at(t[0]), new_index.at(t[1]), new_index.at(t[2])};
    std::rotate(u.begin(), std::min_element(u.begin(), u.end()), u.end());
    out.triangles.push_back(u);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

}  // namespace screwmesh::mesh
