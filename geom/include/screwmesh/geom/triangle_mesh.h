#pragma once
// TriangleMesh: an indexed triangle mesh (vertices in millimetres at the model scale, triangles
// counter-clockwise seen from outside). The plain exchange type between geom's meshing (CGAL),
// export (assimp) and raytrace (Embree); no library type crosses a module boundary.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "screwmesh/geom/vec.h"

namespace screwmesh::geom {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::size_t triangle_count() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }
};

// A named, coloured part of a scene: what is exported as one node and rendered as one object.
// name starts with the kind of solid (cylindroid…, tetrahedron…, link…, assembly…), CONTRACT.md.
struct Part {
  std::string name;
  TriangleMesh mesh;
  Vec3 color = Vec3(0.7, 0.7, 0.7);  // linear RGB in [0, 1]
};

}  // namespace screwmesh::geom
