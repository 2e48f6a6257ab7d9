#pragma once
// Private to screwmesh_export: the assimp scene of a list of parts, one child node per part (a
// mesh on the root node makes assimp 5.2's writers misbehave, docs/dependencies.md), one material per part.
#include <memory>
#include <span>
#include <string>

#include <assimp/scene.h>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// parts: already through remove_degenerate_triangles, names unique and non-empty.
// units_per_mm: the file's length unit per millimetre. Vertices are shared where the surface is
// smooth and split at creases (crease_vertices.h), each with its normal.
std::unique_ptr<aiScene> make_assimp_scene(std::span<const core::Part> parts, const std::string& root_name,
                                           double units_per_mm);

}  // namespace screwmesh::export_
