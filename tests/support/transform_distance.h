#pragma once
// The max-norm distance between two rigid transforms (rotation entries and translation, mixed
// units: compare against a tolerance scaled to the translation's size).
#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::test {

inline double transform_distance(const geom::RigidTransform& a, const geom::RigidTransform& b) {
  return std::max((a.rotation - b.rotation).cwiseAbs().maxCoeff(),
                  (a.translation - b.translation).cwiseAbs().maxCoeff());
}

}  // namespace screwmesh::test
