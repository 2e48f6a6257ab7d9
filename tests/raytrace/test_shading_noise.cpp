// Clean shading (issue 17): on a flat, evenly lit region the picture is smooth. The measure of
// grain: the RMS over a patch of the luminance minus its 5 × 5 neighbourhood's mean (what is left
// after the smooth shading is taken away), in levels of 255.
#include <gtest/gtest.h>

#include <cmath>

#include "screwmesh/raytrace/figure.h"
#include "simple_meshes.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::raytrace;
using geom::Vec3;

// A floor with a block standing on it, seen from above at an angle: the floor next to the block
// lies in its ambient occlusion, and its far part in soft shadow.
Figure floor_and_block() {
  Figure f;
  f.parts.push_back({"floor", test::box_mesh(Vec3(-2, -2, -0.1), Vec3(2, 2, 0)), Vec3(0.8, 0.8, 0.8)});
  f.parts.push_back({"block", test::box_mesh(Vec3(-0.5, -0.5, 0), Vec3(0.5, 0.5, 1.2)), Vec3(0.8, 0.56, 0.28)});
  f.view = View::from(Vec3(0.3, -1, 1.2));
  f.options.width = 640;
  f.options.height = 480;
  f.options.threads = 2;
  f.text.labels = f.text.legend = false;
  return f;
}

// The grain of the patch [x0, x1) × [y0, y1): RMS of L − mean₅ₓ₅(L), in levels.
double grain(const Image& img, int x0, int y0, int x1, int y1) {
  double sum2 = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      double mean = 0;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) mean += img.luminance(x + dx, y + dy);
      const double d = 255.0 * (img.luminance(x, y) - mean / 25.0);
      sum2 += d * d, ++n;
    }
  return std::sqrt(sum2 / n);
}

// The patch of floor beside the block, in its occlusion: pixels around the floor point p.
double grain_beside_block(const Figure& f, const Vec3& p) {
  const Camera cam = frame_figure(f);
  double sx, sy, d;
  cam.project(p, sx, sy, d);
  const int x = int((sx + 1) * 0.5 * f.options.width), y = int((1 - sy) * 0.5 * f.options.height);
  return grain(render_figure(f), x - 12, y - 8, x + 12, y + 8);
}

// The floor in the block's ambient occlusion (in front of it), in its soft shadow (behind it, to
// the right) and in the open.
const Vec3 kOccluded(0, -0.85, 0), kPenumbra(1.0, 0.3, 0), kOpen(-1.4, -1.4, 0);

TEST(ShadingNoise, FlatEvenlyLitFloorIsSmoothInOcclusionShadowAndOpen) {
  const Figure f = floor_and_block();  // the renderer's default sampling
  EXPECT_LT(grain_beside_block(f, kOccluded), 1.0);
  EXPECT_LT(grain_beside_block(f, kPenumbra), 3.0);
  EXPECT_LT(grain_beside_block(f, kOpen), 0.3);
}

TEST(ShadingNoise, MoreShadowAndOcclusionRaysAreWhatMakesItSmooth) {
  // The sampling of before (1 shadow and 2 occlusion rays a camera sample) is grainier: the
  // measure sees the difference.
  Figure f = floor_and_block();
  const double penumbra = grain_beside_block(f, kPenumbra), occluded = grain_beside_block(f, kOccluded);
  f.options.shadow_samples = 1;
  f.options.ao_samples = 2;
  EXPECT_GT(grain_beside_block(f, kPenumbra), 2.0 * penumbra);
  EXPECT_GT(grain_beside_block(f, kOccluded), 1.3 * occluded);
}

}  // namespace
