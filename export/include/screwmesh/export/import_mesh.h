#pragma once
// Reading mesh files back: every format screwmesh writes (binary and ASCII STL, PLY, OBJ + MTL,
// glb, 3MF), each by a small reader of screwmesh's own that checks every count and index before
// it trusts it (issue 19; limits in docs/file_formats.md, "Reading").
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// The largest mesh file the readers take (docs/file_formats.md, "Reading").
inline constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t(1) << 30;

// The parts of a mesh file, judged by its extension (.stl, .ply, .obj, .glb, .3mf, any case): one
// Part per OBJ group (o/g), glTF node holding a mesh, or 3MF build item, named after it (STL and
// PLY, which hold one nameless mesh, and OBJ faces outside any group: after the file's stem),
// coloured with its material (OBJ Kd, glTF baseColorFactor, 3MF base or colour group; PLY the mean
// vertex colour; grey when it has none), node and item transforms applied, lengths in millimetres
// (a glTF file's metres are multiplied by 1000, a 3MF file's numbers by its unit attribute's length
// in millimetres: 25.4 for unit="inch"), in the model's +Z-up frame (a glTF file's +Y up is turned
// back: (x, y, z) → (x, −z, y)). Normals are ignored and exactly coincident vertices of a part
// welded, so a closed solid written unindexed (STL) reads back closed. Points and lines are
// skipped. Throws core::InputError(path, why) when the file cannot be read, is over the reading
// limits, is malformed (the reason names what is wrong, e.g. "face 12: vertex index -5 out of
// range [0, 226)") or holds no triangle; never reads past its data or allocates beyond the limits.
std::vector<core::Part> import_parts(const std::filesystem::path& path);

// Every part of the file in one mesh, each part's vertices kept apart (no welding across parts,
// so that two solids that touch stay two closed solids). Throws as import_parts does.
core::TriangleMesh import_mesh(const std::filesystem::path& path);

// As import_mesh, for a file's bytes that came without a name (`check -`): the format is told by
// the bytes themselves (glb and 3MF magic, PLY header, binary STL size, "solid", OBJ vertex
// lines); an OBJ reads without its .mtl. Throws core::InputError(where, why) as import_parts
// does, and when no format fits.
core::TriangleMesh import_mesh_bytes(std::string_view bytes, const std::string& where);

}  // namespace screwmesh::export_
