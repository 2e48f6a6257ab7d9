#pragma once
// remove_degenerate_triangles: the mesh a file may hold. Every format stores 32-bit floats, so a
// triangle is judged on its corners rounded to float, as the file will hold them.
#include <string_view>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::export_ {

// Returns mesh without its triangles that repeat a vertex index (no surface, no normal; dropping
// one keeps a closed mesh closed) and without the vertices no triangle uses. Throws core::OutputError
// naming part_name and the triangle when a triangle has three distinct indices but zero area in
// float coordinates (a T-junction or a doubled vertex: removing it would open the mesh), when an
// index is out of range, or when a coordinate is not finite.
core::TriangleMesh remove_degenerate_triangles(const core::TriangleMesh& mesh,
                                               std::string_view part_name);

// Checks mesh as remove_degenerate_triangles does, with the same refusals, without copying it:
// true when that would return mesh unchanged (no triangle repeats an index, every vertex is used),
// so that the mesh may be written as it is.
bool has_nothing_to_remove(const core::TriangleMesh& mesh, std::string_view part_name);

}  // namespace screwmesh::export_
