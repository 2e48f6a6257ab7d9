// The same figure traced by every instruction set this CPU has (sse4.2 with 4-wide packets,
// avx and avx2 with 8, avx512 with 16): the same object and line pixels, and nearly the same
// colours. Odd image sizes leave partial packets and tiles at the right and bottom edges.
//
// Why they agree: Embree only names the triangle a ray hits (its watertight test decides that
// alike on every ISA but for rays through an edge, where either neighbour may be named); the
// point, normals and barycentrics are measured by the integrator, and the shading computed, in
// the same IEEE operations in the same order at every width (SSE2, AVX or AVX-512 vectors, no
// FMA: integrator.cpp), and lines are triangle tubes rather than Embree's curves. A pixel can
// then differ only where a sample meets a shared edge: the mean difference bound, 0.25 of an
// 8-bit level, allows about 1 pixel in 1000 to change fully; measured here: 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "screwmesh/raytrace/device.h"
#include "screwmesh/raytrace/render.h"
#include "simple_meshes.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::raytrace;
using geom::Vec3;

constexpr int kW = 203, kH = 117;

// Parts that shadow and occlude each other, a curved open surface and tubes.
Scene test_scene(const Device& device) {
  std::vector<core::Part> parts = {
      {"ground", test::box_mesh(Vec3(-4, -3, -0.2), Vec3(4, 3, 0)), Vec3(0.8, 0.8, 0.8)},
      {"box", test::box_mesh(Vec3(-2.5, -1, 0), Vec3(-1.2, 0.5, 1.4)), Vec3(0.3, 0.5, 0.8)},
      {"sphere", test::sphere_mesh(Vec3(1.5, 0.5, 1.0), 1.0, 32, 64), Vec3(0.8, 0.2, 0.1)},
      {"sheet", test::grid_mesh(40, 20, [](int j, int i) {
         const double th = M_PI * j / 40, s = -1.2 + 2.4 * i / 20;
         return Vec3(s * std::cos(th), -1.8 + s * std::sin(th), 1.6 + 0.5 * std::sin(2 * th));
       }), Vec3(0.9, 0.6, 0.2)}};
  std::vector<Polyline> lines = {{{Vec3(0, 0, 0), Vec3(0, 0, 3)}, Vec3(0.1, 0.1, 0.1), 0, {}},
                                 {{Vec3(-3, 2, 0.5), Vec3(0, 2, 2.5), Vec3(3, 2, 0.5)}, Vec3(0.7, 0.1, 0.1), 0, {}}};
  return Scene(parts, lines, 35.0, device);
}

struct Shot {
  Image lit;        // the figure as the tool draws it
  Image unlined;    // the same without silhouettes and creases
  Image coverage;   // unlined on a transparent background: alpha is what the objects cover
  int packet_width = 0;
};

Shot shoot(const std::string& isa) {
  const Device device("isa=" + isa);
  const Scene scene = test_scene(device);
  const Camera cam = frame_camera(scene.framing_points(), View::isometric(), Projection::perspective,
                                  kW, kH, 0.05);
  RenderOptions o;
  o.width = kW, o.height = kH, o.samples_per_pixel = 4;
  Shot s;
  RenderStats stats;
  s.lit = render(scene, cam, o, &stats);
  s.packet_width = stats.packet_width;
  o.silhouettes = o.creases = false;
  s.unlined = render(scene, cam, o);
  o.background = Background::transparent;
  s.coverage = render(scene, cam, o);
  return s;
}

bool on_line(const Shot& s, int x, int y) { return s.lit.at(x, y) != s.unlined.at(x, y); }

// Mean absolute difference of the RGB values, in 8-bit levels.
double mean_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) sum += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
  return sum / (3.0 * a.width * a.height);
}

TEST(RenderIsa, EveryIsaDrawsTheSameObjectsAndLines) {
  const auto isas = cpu_isas();
  ASSERT_FALSE(isas.empty());
  const Shot reference = shoot(isas.front());
  int line_pixels = 0, object_pixels = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) line_pixels += on_line(reference, x, y), object_pixels += reference.coverage.at(x, y)[3] > 0;
  ASSERT_GT(line_pixels, 500);
  ASSERT_GT(object_pixels, kW * kH / 4);
  for (std::size_t k = 1; k < isas.size(); ++k) {
    const Shot s = shoot(isas[k]);
    EXPECT_NE(s.packet_width, 0);
    int objects_differ = 0, lines_differ = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        objects_differ += s.coverage.at(x, y)[3] != reference.coverage.at(x, y)[3];
        lines_differ += on_line(s, x, y) != on_line(reference, x, y);
      }
    EXPECT_EQ(objects_differ, 0) << isas[k] << " against " << isas.front();
    EXPECT_EQ(lines_differ, 0) << isas[k] << " against " << isas.front();
    const double mean = mean_difference(s.lit, reference.lit);
    RecordProperty(isas[k] + "_mean_difference", std::to_string(mean));
    std::printf("%s against %s: mean |ΔRGB| %.4f levels, %d objects / %d lines differ of %d / %d\n", isas[k].c_str(), isas.front().c_str(), mean, objects_differ, lines_differ, object_pixels, line_pixels);
    EXPECT_LT(mean, 0.25) << isas[k];
  }
}

// Packets of the pinned width trace every pixel, partial packets at the image edges included:
// the image at each width has no pixel left at the film's zero.
TEST(RenderIsa, PartialPacketsAtTheEdgesAreTraced) {
  for (const std::string& isa : cpu_isas()) {
    const Shot s = shoot(isa);
    EXPECT_EQ(s.packet_width, isa == "avx512" ? 16 : isa == "sse4.2" ? 4 : 8) << isa;
    for (int y = 0; y < kH; ++y)
      for (int x : {0, kW - 1}) EXPECT_EQ(s.lit.at(x, y)[3], 255) << isa << " " << x << "," << y;
    for (int x = 0; x < kW; ++x) EXPECT_EQ(s.lit.at(x, kH - 1)[3], 255) << isa << " " << x;
  }
}

}  // namespace
