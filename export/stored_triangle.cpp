#include "stored_triangle.h"

#include <string>

#include "float_precision.h"
#include "screwmesh/export/export_error.h"

namespace screwmesh::io {
namespace {

[[noreturn]] void refuse(std::string_view part, std::size_t t, const std::string& why) {
  throw ExportError("part '" + std::string(part) + "': triangle " + std::to_string(t) + " " + why);
}

}  // namespace

std::optional<StoredTriangle> stored_triangle(const geom::TriangleMesh& mesh, std::size_t t,
                                              std::string_view part_name) {
  const auto& tri = mesh.triangles[t];
  const std::size_t n = mesh.vertices.size();
  for (std::uint32_t i : tri)
    if (i >= n) refuse(part_name, t, "has vertex index " + std::to_string(i) + " of " + std::to_string(n));
  if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) return std::nullopt;
  StoredTriangle s;
  for (int k = 0; k < 3; ++k) s.corner[k] = stored_as_float(mesh.vertices[tri[k]]);
  if (!s.corner[0].allFinite() || !s.corner[1].allFinite() || !s.corner[2].allFinite())
    refuse(part_name, t, "has a coordinate that is not a finite float");
  s.area_normal = (s.corner[1] - s.corner[0]).cross(s.corner[2] - s.corner[0]);
  if (s.area_normal.squaredNorm() == 0.0) refuse(part_name, t, "is degenerate (zero area in float coordinates)");
  return s;
}

}  // namespace screwmesh::io
