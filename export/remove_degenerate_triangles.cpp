#include "screwmesh/export/remove_degenerate_triangles.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "stored_mesh.h"

namespace screwmesh::export_ {

bool has_nothing_to_remove(const core::TriangleMesh& mesh, std::string_view part_name) {
  // A bit per vertex, not a copy: copying a large mesh cost more than writing its STL (bench_export).
  std::vector<bool> used(mesh.vertices.size(), false);
  bool clean = true;
  for_each_stored_batch(StoredMesh(mesh, part_name), [&](const StoredBatch& b) { clean = clean && b.dropped == 0; });
  for (const auto& tri : mesh.triangles)
    for (std::uint32_t i : tri) used[i] = true;
  return clean && std::find(used.begin(), used.end(), false) == used.end();
}

core::TriangleMesh remove_degenerate_triangles(const core::TriangleMesh& mesh,
                                               std::string_view part_name) {
  constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> new_index(mesh.vertices.size(), unused);
  core::TriangleMesh out;
  out.triangles.reserve(mesh.triangles.size());
  out.vertices.reserve(mesh.vertices.size());
  for_each_stored_batch(StoredMesh(mesh, part_name), [&](const StoredBatch& b) {
    for (std::size_t k = 0; k < b.size; ++k) {
      const auto& tri = mesh.triangles[b.triangle[k]];
      std::array<std::uint32_t, 3> kept{};
      for (int c = 0; c < 3; ++c) {
        std::uint32_t& slot = new_index[tri[c]];
        if (slot == unused) {
          slot = std::uint32_t(out.vertices.size());
          out.vertices.push_back(mesh.vertices[tri[c]]);
        }
        kept[c] = slot;
      }
      out.triangles.push_back(kept);
    }
  });
  return out;
}

}  // namespace screwmesh::export_
