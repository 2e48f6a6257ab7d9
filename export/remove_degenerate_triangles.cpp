#include "screwmesh/export/remove_degenerate_triangles.h"

#include <cstdint>
#include <limits>
#include <string>

#include "float_precision.h"
#include "screwmesh/export/export_error.h"

namespace screwmesh::io {
namespace {

[[noreturn]] void refuse(std::string_view part, std::size_t t, const std::string& why) {
  throw ExportError("part '" + std::string(part) + "': triangle " + std::to_string(t) + " " + why);
}

}  // namespace

geom::TriangleMesh remove_degenerate_triangles(const geom::TriangleMesh& mesh,
                                               std::string_view part_name) {
  constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  const std::size_t n = mesh.vertices.size();
  std::vector<std::uint32_t> new_index(n, unused);
  geom::TriangleMesh out;
  out.triangles.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (std::uint32_t i : tri)
      if (i >= n) refuse(part_name, t, "has vertex index " + std::to_string(i) + " of " + std::to_string(n));
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) continue;
    const geom::Vec3 a = stored_as_float(mesh.vertices[tri[0]]);
    const geom::Vec3 b = stored_as_float(mesh.vertices[tri[1]]);
    const geom::Vec3 c = stored_as_float(mesh.vertices[tri[2]]);
    if (!a.allFinite() || !b.allFinite() || !c.allFinite())
      refuse(part_name, t, "has a coordinate that is not a finite float");
    if ((b - a).cross(c - a).squaredNorm() == 0.0)
      refuse(part_name, t, "is degenerate (zero area in float coordinates)");
    std::array<std::uint32_t, 3> kept{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& slot = new_index[tri[k]];
      if (slot == unused) {
        slot = std::uint32_t(out.vertices.size());
        out.vertices.push_back(mesh.vertices[tri[k]]);
      }
      kept[k] = slot;
    }
    out.triangles.push_back(kept);
  }
  return out;
}

}  // namespace screwmesh::io
