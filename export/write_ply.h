#pragma once
// Private to screwmesh_export: binary PLY written directly. PLY is a mesh-processing format
// (MeshLab, Blender): each position is stored once and the faces index it, so that the file's
// topology is the solid's (assimp's writer stores what its scene holds, one vertex per position
// and normal, which opens a solid at every crease); the part's colour is per-vertex colour, the
// colour those tools read from a PLY.
#include <filesystem>
#include <span>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// Writes the union of parts (through remove_degenerate_triangles, names checked) to `file` as
// binary little-endian PLY: per vertex x, y, z (float, mm) and red, green, blue (uchar, the
// part's colour), per face a list of three uint indices, in the parts' own vertex and triangle
// order; no normals (readers compute them from the shared vertices). Throws core::OutputError on an
// I/O failure (messages name `shown`).
void write_ply(std::span<const core::Part> parts, const std::filesystem::path& file, const std::filesystem::path& shown);

}  // namespace screwmesh::export_
