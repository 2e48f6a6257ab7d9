#pragma once
// Reading mesh files back (through assimp): every format screwmesh writes, and whatever else
// assimp reads.
#include <filesystem>
#include <vector>

#include "screwmesh/geom/triangle_mesh.h"

namespace screwmesh::io {

// The parts of a mesh file: one Part per node that carries meshes, named after the node (else
// its mesh; for STL and PLY, which hold one nameless mesh, after the file's stem), coloured with
// its material's diffuse colour (grey when it has none), node transforms applied, lengths in
// millimetres (a glTF file's metres are multiplied by 1000, a 3MF file's numbers by its unit
// attribute's length in millimetres: 25.4 for unit="inch"), in the model's +Z-up frame (a glTF
// file's +Y up is turned back: (x, y, z) → (x, −z, y)). Normals are dropped and exactly
// coincident vertices welded, so a closed solid written unindexed (STL) reads back closed.
// Points and lines are skipped. Throws geom::InputError(path, why) when the file cannot be read
// or holds no triangle.
std::vector<geom::Part> import_parts(const std::filesystem::path& path);

// Every part of the file in one mesh, each part's vertices kept apart (no welding across parts,
// so that two solids that touch stay two closed solids). Throws as import_parts does.
geom::TriangleMesh import_mesh(const std::filesystem::path& path);

}  // namespace screwmesh::io
