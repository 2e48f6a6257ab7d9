#pragma once
// write_mesh: one mesh file of several parts (the assembly), in one of the MeshFormats.
#include <filesystem>
#include <span>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/export/mesh_format.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// Writes parts to path in format f, lengths in millimetres (glTF: metres, file_units_per_millimetre,
// and +Y up by a rotation on the root node). OBJ, glTF and 3MF keep one named node, mesh and
// material colour per part; STL and PLY hold their union. Triangles repeating an index are dropped
// first (remove_degenerate_triangles). STL (binary and ASCII, its solid named after the one part or
// the file's stem), PLY and glb are written here, OBJ by assimp, 3MF by lib3mf
// (docs/file_formats.md). Every STL facet normal is the normal of the facet's own stored corners;
// PLY, glb and 3MF store each position once (a closed solid is closed as stored), PLY with the
// part's colour per vertex; OBJ shares positions and gets angle-weighted vertex normals split at
// creases of more than 30°; PLY, glb and 3MF have no normals. OBJ also writes path with extension
// .mtl. The bytes depend on the parts alone. Staged into `out`: nothing appears until
// out.commit(). Returns the number of triangles written. Throws core::OutputError: empty or duplicate
// part names, no parts, degenerate geometry, write failure.
std::size_t write_mesh(std::span<const core::Part> parts, const std::filesystem::path& path, MeshFormat f,
                       core::AtomicOutput& out);

// The same, committed at once: on failure neither a partial file nor a temporary is left.
std::size_t write_mesh(std::span<const core::Part> parts, const std::filesystem::path& path, MeshFormat f);

}  // namespace screwmesh::export_
