#pragma once
// Private to screwmesh_export: glTF 2.0 binary (.glb) written directly, not through assimp. assimp
// 5.2's glb2 writer lists extensions no material uses (KHR_materials_volume, FB_ngon_encoding,
// which the Khronos validator reports), has no way to put the +Y-up rotation on the root node,
// and aborts on some material properties (docs/dependencies.md); the few objects a mesh file needs are
// simple to write here, and the validator checks them (test_glb.cpp).
#include <filesystem>
#include <span>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// Writes parts (through remove_degenerate_triangles, names checked) to `file`: a root node named
// root_name that turns the model's +Z up to glTF's +Y up (a rotation of −90° about +X: (x, y, z)
// → (x, z, −y)), one child node, mesh and material per part; positions in metres (mm / 1000), each
// stored once and indexed (no normals: readers compute the facets' own, so that a solid stays
// closed as stored), the part's colour as a dielectric base colour. Bytes depend on the parts alone. Throws core::OutputError
// on an I/O failure (messages name `shown`).
void write_glb(std::span<const core::Part> parts, const std::string& root_name, const std::filesystem::path& file,
               const std::filesystem::path& shown);

}  // namespace screwmesh::export_
