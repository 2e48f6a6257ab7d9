// See-through surfaces (issue 17): a part of opacity below 1 shows what lies behind it, in the
// right order, and casts no shadow; an opaque one hides it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "screwmesh/core/error.h"
#include "screwmesh/raytrace/figure.h"
#include "simple_meshes.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::raytrace;
using geom::Vec3;

// A red ball behind a thin grey slab, seen from the front (−y) through the slab.
Figure ball_behind_slab() {
  Figure f;
  f.parts.push_back({"ball", test::sphere_mesh(Vec3(0, 2, 0), 0.8), Vec3(0.8, 0.05, 0.05)});
  f.parts.push_back({"slab", test::box_mesh(Vec3(-2, -0.05, -1.5), Vec3(2, 0.05, 1.5)), Vec3(0.6, 0.6, 0.6)});
  f.view = View::front();
  f.projection = Projection::orthographic;
  f.options.width = 96;
  f.options.height = 72;
  f.options.threads = 2;
  f.text.labels = f.text.legend = false;
  return f;
}

// Red minus the larger of green and blue, averaged over the centre 8 × 8 pixels (where the ball lies).
double redness(const Image& img) {
  double sum = 0;
  for (int y = img.height / 2 - 4; y < img.height / 2 + 4; ++y)
    for (int x = img.width / 2 - 4; x < img.width / 2 + 4; ++x) {
      const auto p = img.at(x, y);
      sum += int(p[0]) - std::max(int(p[1]), int(p[2]));
    }
  return sum / 64.0;
}

TEST(SeeThrough, AnOpaqueSurfaceHidesTheBallASeeThroughOneShowsIt) {
  Figure f = ball_behind_slab();
  const Image opaque = render_figure(f);
  f.opacity["slab"] = 0.35;
  const Image see_through = render_figure(f);
  EXPECT_LT(std::abs(redness(opaque)), 3.0);  // grey: the slab only
  EXPECT_GT(redness(see_through), 40.0);      // the ball through it
  // Away from the ball both show the slab over the background, the see-through one lighter.
  const auto a = opaque.at(6, 6), b = see_through.at(6, 6);
  EXPECT_LT(a[0], b[0]);
  EXPECT_EQ(b[0], b[1]);  // still grey: nothing coloured behind it there
}

TEST(SeeThrough, OrderIsFrontToBack) {
  // Two see-through slabs in front of the ball, green before blue: the nearer colours more.
  Figure f = ball_behind_slab();
  f.parts[1] = {"green", test::box_mesh(Vec3(-2, -0.65, -1.5), Vec3(2, -0.55, 1.5)), Vec3(0.05, 0.7, 0.05)};
  f.parts.push_back({"blue", test::box_mesh(Vec3(-2, 0.55, -1.5), Vec3(2, 0.65, 1.5)), Vec3(0.05, 0.05, 0.7)});
  f.opacity = {{"green", 0.5}, {"blue", 0.5}};
  const Image green_first = render_figure(f);
  std::swap(f.parts[1].color, f.parts[2].color);  // now blue is the nearer
  const Image blue_first = render_figure(f);
  const auto g = green_first.at(6, 6), b = blue_first.at(6, 6);
  EXPECT_GT(int(g[1]) - int(g[2]), 20);
  EXPECT_GT(int(b[2]) - int(b[1]), 20);
}

TEST(SeeThrough, ASeeThroughSurfaceCastsNoShadow) {
  // Seen from above and lit low from the front (−y), the ball lies in the slab's shadow: behind
  // an opaque slab it is darker than with no slab at all; behind a see-through one, whose shadow
  // rays pass through, it is as bright as with none. One camera for the three (framed with the
  // slab), so that the same pixels are compared.
  Figure f = ball_behind_slab();
  f.view = View::top();
  f.options.light_direction = Vec3(0, -1, 0.3);  // camera coordinates: right, up (+y), toward the eye (+z)
  f.options.ao_samples = 0;
  f.camera = frame_figure(f);
  const auto ball_luminance = [&](const Image& img) {
    double cx, cy, d;  // the ball's centre in pixels, and its radius
    f.camera->project(Vec3(0, 2, 0.8), cx, cy, d);
    double ex, ey;
    f.camera->project(Vec3(0.6, 2, 0.8), ex, ey, d);
    const double px = 0.5 * (cx + 1) * img.width, py = 0.5 * (1 - cy) * img.height;
    const double r = 0.5 * (ex - cx) * img.width;
    double sum = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (std::hypot(x + 0.5 - px, y + 0.5 - py) < r) sum += img.luminance(x, y), ++n;
    return sum / std::max(n, 1);
  };
  const double opaque = ball_luminance(render_figure(f));
  f.opacity["slab"] = 0.35;
  const double see_through = ball_luminance(render_figure(f));
  f.opacity.clear();
  f.parts.pop_back();
  const double unshadowed = ball_luminance(render_figure(f));
  EXPECT_GT(unshadowed, opaque + 0.05) << "the opaque slab shadows the ball";
  // The same camera rays over the ball (none meets the slab) and the same shadow rays, whose hits
  // on the see-through slab are ignored: the pixels come out alike to the bit. Half an 8-bit level
  // of mean luminance leaves room only for rounding; the opaque slab's shadow is 30 times that,
  // and a shadow darkened by the slab's opacity (0.35) 10 times.
  EXPECT_NEAR(see_through, unshadowed, 0.5 / 255) << opaque;
}

TEST(SeeThrough, OpacityOutsideZeroOneIsRefusedNamingThePart) {
  Figure f = ball_behind_slab();
  f.opacity["slab"] = 0.0;
  try {
    render_figure(f);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "opacity.slab");
  }
}

}  // namespace
