#include "screwmesh/export/remove_degenerate_triangles.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "stored_triangle.h"

namespace screwmesh::io {

bool has_nothing_to_remove(const geom::TriangleMesh& mesh, std::string_view part_name) {
  // A bit per vertex, not a copy: copying a large mesh cost more than writing its STL (bench_export).
  std::vector<bool> used(mesh.vertices.size(), false);
  bool clean = true;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!stored_triangle(mesh, t, part_name)) clean = false;
    for (std::uint32_t i : mesh.triangles[t]) used[i] = true;
  }
  return clean && std::find(used.begin(), used.end(), false) == used.end();
}

geom::TriangleMesh remove_degenerate_triangles(const geom::TriangleMesh& mesh,
                                               std::string_view part_name) {
  constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> new_index(mesh.vertices.size(), unused);
  geom::TriangleMesh out;
  out.triangles.reserve(mesh.triangles.size());
  out.vertices.reserve(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!stored_triangle(mesh, t, part_name)) continue;
    std::array<std::uint32_t, 3> kept{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& slot = new_index[mesh.triangles[t][k]];
      if (slot == unused) {
        slot = std::uint32_t(out.vertices.size());
        out.vertices.push_back(mesh.vertices[mesh.triangles[t][k]]);
      }
      kept[k] = slot;
    }
    out.triangles.push_back(kept);
  }
  return out;
}

}  // namespace screwmesh::io
