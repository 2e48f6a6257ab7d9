#pragma once
// TriangleMesh: an indexed triangle mesh (vertices in millimetres at the model scale, triangles
// counter-clockwise seen from outside). The plain exchange type between geom's meshing (CGAL),
// export and raytrace (Embree); no library type crosses a module boundary.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace screwmesh::core {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::size_t triangle_count() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }
};

}  // namespace screwmesh::core
