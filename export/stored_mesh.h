#pragma once
// Private to screwmesh_export: a mesh as a file stores it, judged by the rules of
// remove_degenerate_triangles (every format stores 32-bit floats).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::export_ {

using StoredPoint = std::array<float, 3>;  // mm, as the file holds it

// A run of triangles as stored, in columns (structure of arrays) so that the arithmetic over them
// vectorises: for each kept triangle k, its index in the mesh, its corners, and the area normal
// (b − a) × (c − a) of those corners taken in double (along the facet normal, |·| = 2·area, mm²).
struct StoredBatch {
  static constexpr std::size_t kCapacity = 256;
  std::size_t size = 0;     // kept triangles
  std::size_t dropped = 0;  // triangles that repeat an index
  std::uint32_t triangle[kCapacity];
  const StoredPoint* corner[3][kCapacity];
  double nx[kCapacity], ny[kCapacity], nz[kCapacity];
};

// The vertices of a mesh rounded to float once (a vertex is shared by about six triangles), and
// its triangles judged on them.
class StoredMesh {
 public:
  // Keeps a reference to mesh and part_name: both must outlive this object.
  StoredMesh(const core::TriangleMesh& mesh, std::string_view part_name);

  // Triangles [begin, end) as stored, at most StoredBatch::kCapacity of them, into `batch`. A
  // triangle that repeats an index is dropped (no surface). Throws core::OutputError naming the part
  // and the triangle when an index is out of range, a corner is not a finite float, or the
  // stored triangle has zero area (three distinct corners: a T-junction or a doubled vertex,
  // which dropping would open).
  void judge(std::size_t begin, std::size_t end, StoredBatch& batch) const;

  std::size_t triangle_count() const { return mesh_.triangles.size(); }

 private:
  void gather(std::size_t begin, std::size_t end, StoredBatch& batch) const;
  [[noreturn]] void refuse_index(std::size_t t) const;
  [[noreturn]] void refuse(std::size_t t, const std::string& why) const;

  const core::TriangleMesh& mesh_;
  std::string_view part_name_;
  std::vector<StoredPoint> stored_;
  bool all_finite_ = true;
};

// Calls visit(batch) for every run of mesh's triangles as stored, in order.
template <class Visit>
void for_each_stored_batch(const StoredMesh& mesh, Visit&& visit) {
  StoredBatch batch;
  for (std::size_t t = 0; t < mesh.triangle_count(); t += StoredBatch::kCapacity) {
    mesh.judge(t, std::min(t + StoredBatch::kCapacity, mesh.triangle_count()), batch);
    visit(batch);
  }
}

}  // namespace screwmesh::export_
