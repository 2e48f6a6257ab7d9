#pragma once
// Private to screwmesh_export: one triangle as a file stores it, judged by the rules of
// remove_degenerate_triangles (every format stores 32-bit floats).
#include <cstddef>
#include <optional>
#include <string_view>

#include "screwmesh/geom/triangle_mesh.h"

namespace screwmesh::io {

struct StoredTriangle {
  geom::Vec3 corner[3];    // the corners rounded to float (held in double), mm
  geom::Vec3 area_normal;  // (b − a) × (c − a) of the rounded corners: along the facet normal, |·| = 2·area, mm²
};

// Triangle t of mesh as stored; nullopt when it repeats an index (no surface: it is dropped).
// Throws ExportError naming part_name and t when an index is out of range, a coordinate is not a
// finite float, or the stored triangle has zero area (three distinct corners: a T-junction or a
// doubled vertex, which dropping would open).
std::optional<StoredTriangle> stored_triangle(const geom::TriangleMesh& mesh, std::size_t t,
                                              std::string_view part_name);

}  // namespace screwmesh::io
