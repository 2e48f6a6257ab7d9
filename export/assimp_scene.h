#pragma once
// Private to screwmesh_export: the assimp scene of a list of parts, one child node per part (a
// mesh on the root node makes assimp 5.2's writers misbehave, STACK.md), one material per part.
#include <memory>
#include <span>
#include <string>

#include <assimp/scene.h>

#include "screwmesh/geom/triangle_mesh.h"

namespace screwmesh::io {

enum class NormalStyle {
  facet,   // three vertices of its own per triangle, each with the facet normal (STL)
  crease,  // a vertex shared where the surface is smooth, split where faces meet at > 30° (angle-weighted)
};

// parts: already through remove_degenerate_triangles, names unique and non-empty.
// units_per_mm: the file's length unit per millimetre (0.001 for glTF).
std::unique_ptr<aiScene> make_assimp_scene(std::span<const geom::Part> parts, const std::string& root_name,
                                           NormalStyle normals, double units_per_mm);

}  // namespace screwmesh::io
