#pragma once
// Part: a named, coloured solid — what is exported as one node (one file, one 3MF object) and
// rendered as one object. The colour lives here, not in geom, because it belongs to what is
// shown and printed, not to the kinematics.
#include <Eigen/Core>

#include <string>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::core {

// name starts with the kind of solid (cylindroid…, tetrahedron…, link…, assembly…), docs/cli.md.
struct Part {
  std::string name;
  TriangleMesh mesh;
  Eigen::Vector3d color = Eigen::Vector3d(0.7, 0.7, 0.7);  // linear RGB in [0, 1]
};

}  // namespace screwmesh::core
