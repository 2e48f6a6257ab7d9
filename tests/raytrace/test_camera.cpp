// Camera framing and the per-pixel sampler.
#include <gtest/gtest.h>

#include <random>

#include "screwmesh/raytrace/camera.h"
#include "screwmesh/raytrace/sampler.h"
#include "screwmesh/geom/vec.h"

namespace {

using namespace screwmesh::raytrace;

std::vector<Vec3> random_cloud(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> s(0.1, 10);
  const Vec3 scale(s(rng), s(rng), s(rng)), offset(10 * n(rng), 10 * n(rng), 10 * n(rng));
  std::vector<Vec3> pts;
  for (int i = 0; i < 200; ++i) pts.push_back(offset + Vec3(n(rng), n(rng), n(rng)).cwiseProduct(scale));
  return pts;
}

// Framing puts the extent exactly at the margin on its tighter axis and centres it.
TEST(Camera, FramingFillsToTheMarginAndCentres) {
  const double margin = 0.07, fill = 1 - 2 * margin;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const auto pts = random_cloud(seed);
    const View view = View::from(Vec3(std::cos(seed), std::sin(seed), 0.3 * seed - 3));
    for (Projection proj : {Projection::perspective, Projection::orthographic}) {
      const Camera c = frame_camera(pts, view, proj, 320, 200, margin);
      double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
      for (const Vec3& p : pts) {
        double sx, sy, depth;
        c.project(p, sx, sy, depth);
        EXPECT_GT(depth, 0);
        lo_x = std::min(lo_x, sx), hi_x = std::max(hi_x, sx);
        lo_y = std::min(lo_y, sy), hi_y = std::max(hi_y, sy);
      }
      const double reach = std::max({-lo_x, hi_x, -lo_y, hi_y});
      EXPECT_NEAR(reach, fill, 1e-6) << seed;
      EXPECT_LE(reach, fill + 1e-6);  // the eye is stored in float
      EXPECT_NEAR(lo_x + hi_x, 0, 1e-6) << seed;
      EXPECT_NEAR(lo_y + hi_y, 0, 1e-6) << seed;
    }
  }
}

TEST(Camera, RayThroughProjectedPointHitsIt) {
  const Vec3 p(0.3, -1.2, 2.0);
  for (Projection proj : {Projection::perspective, Projection::orthographic}) {
    const std::vector<Vec3> pts{Vec3(-3, -3, -3), Vec3(3, 3, 3)};
    const Camera c = frame_camera(pts, View::isometric(), proj, 100, 100);
    double sx, sy, depth;
    c.project(p, sx, sy, depth);
    const CameraRay r = c.ray(float(sx), float(sy));
    const Vec3 o(r.ox, r.oy, r.oz), d(r.dx, r.dy, r.dz);
    EXPECT_NEAR(d.norm(), 1, 1e-6);
    EXPECT_LT((p - o).cross(d).norm(), 1e-5);  // p lies on the ray
  }
}

TEST(Camera, NamedViewsLookAlongTheAxes) {
  const std::vector<Vec3> pts{Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  const Camera front = frame_camera(pts, View::front(), Projection::orthographic, 10, 10);
  EXPECT_NEAR(front.forward().y(), 1, 1e-12);
  EXPECT_NEAR(front.up().z(), 1, 1e-12);
  const Camera top = frame_camera(pts, View::top(), Projection::orthographic, 10, 10);
  EXPECT_NEAR(top.forward().z(), -1, 1e-12);
  EXPECT_NEAR(top.up().y(), 1, 1e-12);
  const Camera side = frame_camera(pts, View::side(), Projection::orthographic, 10, 10);
  EXPECT_NEAR(side.forward().x(), -1, 1e-12);
  // Looking straight down the up vector still gives a valid camera.
  const View down = View::from(Vec3::UnitZ(), Vec3::UnitZ());
  EXPECT_NEAR(down.up.dot(down.toward_eye), 0, 1e-12);
}

TEST(Sampler, DeterministicPerPixelAndLowDiscrepancy) {
  const PixelSampler a(7, 3, 4), b(7, 3, 4), c(7, 4, 3), d(8, 3, 4);
  EXPECT_EQ(a.get(5, 2).u, b.get(5, 2).u);
  EXPECT_NE(a.get(5, 2).u, c.get(5, 2).u);
  EXPECT_NE(a.get(5, 2).u, d.get(5, 2).u);
  EXPECT_NE(a.get(5, 2).u, a.get(5, 3).u);
  // 1024 points of one dimension: every cell of a 16 × 16 grid gets 4 ± 2 (random would not).
  int cells[16][16] = {};
  for (std::uint32_t i = 0; i < 1024; ++i) {
    const Sample2 s = a.get(i, 1);
    ASSERT_GE(s.u, 0.0f);
    ASSERT_LT(s.u, 1.0f);
    ASSERT_GE(s.v, 0.0f);
    ASSERT_LT(s.v, 1.0f);
    ++cells[int(s.u * 16)][int(s.v * 16)];
  }
  for (auto& row : cells)
    for (int n : row) {
      EXPECT_GE(n, 2);
      EXPECT_LE(n, 6);
    }
}

}  // namespace
