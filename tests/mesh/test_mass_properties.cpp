// Mass properties: a box turned and moved has its volume, centroid and inertia exactly; a fine
// rod those of its cylinder within the polygon's error; the sum is independent of the mesh's place.
#include <cmath>

#include <gtest/gtest.h>

#include "screwmesh/mesh/mass_properties.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/transform_mesh.h"

namespace screwmesh::mesh {
namespace {

using geom::Mat3;
using geom::Vec3;

// The box [0, x] × [0, y] × [0, z], outward.
core::TriangleMesh box(double x, double y, double z) {
  core::TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1 ? x : 0, i & 2 ? y : 0, i & 4 ? z : 0);
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TEST(MassProperties, ATurnedMovedBoxHasItsVolumeCentroidAndInertia) {
  const double x = 3, y = 5, z = 11;
  const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  const geom::RigidTransform d{r, Vec3(120, -40, 7)};
  const MassProperties p = mass_properties(transform_mesh(box(x, y, z), d));
  const double v = x * y * z;
  EXPECT_NEAR(p.volume, v, 1e-10 * v);
  EXPECT_LT((p.centroid - d.apply_point(Vec3(x / 2, y / 2, z / 2))).norm(), 1e-10);
  const Mat3 local = (v / 12.0 * Vec3(y * y + z * z, x * x + z * z, x * x + y * y)).asDiagonal();
  const Mat3 want = r * local * r.transpose();
  EXPECT_LT((p.inertia - want).cwiseAbs().maxCoeff(), 1e-9 * want.norm());
}

TEST(MassProperties, AFineRodHasItsCylindersInertia) {
  const Vec3 a(10, 20, 30), b(40, -10, 50);
  const double r = 4, h = (b - a).norm();
  const MassProperties p = mass_properties(rod_mesh(a, b, r, 720));
  const double v = M_PI * r * r * h;
  EXPECT_NEAR(p.volume, v, 1e-4 * v);  // the 720-gon's area is 1.3e-5 short of the circle's
  EXPECT_LT((p.centroid - 0.5 * (a + b)).norm(), 1e-9);
  const Vec3 u = (b - a) / h;
  EXPECT_NEAR(u.dot(p.inertia * u), v * r * r / 2, 1e-4 * v * r * r);  // about the axis
  const Vec3 w = u.cross(Vec3::UnitX()).normalized();
  EXPECT_NEAR(w.dot(p.inertia * w), v * (3 * r * r + h * h) / 12, 1e-4 * v * h * h / 12);  // across it
}

TEST(MassProperties, AnInwardMeshHasNegativeVolume) {
  core::TriangleMesh m = box(1, 2, 3);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(mass_properties(m).volume, -6.0, 1e-12);
}

}  // namespace
}  // namespace screwmesh::mesh
