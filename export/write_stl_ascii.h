#pragma once
// Private to screwmesh_export: ASCII STL written directly. assimp 5.2's writer names every solid
// "AssimpScene" and averages vertex normals into facet normals (docs/dependencies.md); here each part is a solid
// of its own name and each facet the normal of its own stored corners, as in binary STL.
#include <filesystem>
#include <span>
#include <string>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// Writes parts (names checked) to `file` as ASCII STL, one `solid NAME … endsolid NAME` a part,
// named after it (whitespace replaced by '_', so that a reader takes it whole), lengths in
// millimetres, every number in the shortest form that reads back to the stored float. Triangles
// are judged as for binary STL (StoredMesh): one repeating an index is dropped, one no file can
// hold throws core::OutputError, as does an I/O failure (messages name `shown`). Returns the facets
// written.
std::size_t write_stl_ascii(std::span<const core::Part> parts, const std::filesystem::path& file,
                            const std::filesystem::path& shown);

}  // namespace screwmesh::export_
