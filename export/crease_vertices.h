#pragma once
// Private to screwmesh_export: the vertices a renderer-oriented format (OBJ, glTF) stores, one per
// position and normal: shared where the surface is smooth, split where faces meet at a crease.
#include <array>
#include <cstdint>
#include <vector>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::export_ {

struct CreaseVertices {
  std::vector<std::array<float, 3>> positions;  // file units (mm · scale), rounded to float
  std::vector<std::array<float, 3>> normals;    // unit, angle-weighted over the smooth faces
  std::vector<std::array<std::uint32_t, 3>> triangles;  // into positions/normals, mesh's order
};

// Faces meeting at more than this angle (degrees) keep their own normals at a shared corner.
inline constexpr double kCreaseAngleDeg = 30.0;

// mesh's vertices scaled by `scale` (file units per mm), each split into as many copies as there
// are distinct normals among its corners; a corner's normal averages, weighted by corner angle,
// the faces around its vertex within kCreaseAngleDeg of its own face. Vertices come in order of
// first use, so the output depends on mesh alone. mesh: no triangle repeats an index.
CreaseVertices crease_vertices(const core::TriangleMesh& mesh, double scale);

}  // namespace screwmesh::export_
