// The renderer on small images: where things are, what is lit, what is shadowed, determinism.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

#include "screwmesh/core/error.h"
#include "screwmesh/raytrace/figure.h"
#include "screwmesh/raytrace/png.h"
#include "screwmesh/raytrace/render.h"
#include "simple_meshes.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::raytrace;
using geom::Vec3;

constexpr int kW = 64, kH = 48;

RenderOptions small_options() {
  RenderOptions o;
  o.width = kW;
  o.height = kH;
  o.samples_per_pixel = 4;
  o.threads = 2;
  return o;
}

// The pixel (column, row) where world point p lands.
std::pair<int, int> pixel_of(const Camera& c, const Vec3& p) {
  double sx, sy, depth;
  c.project(p, sx, sy, depth);
  return {int((sx + 1) * 0.5 * kW), int((1 - sy) * 0.5 * kH)};
}

Scene red_sphere() {
  return Scene({{"sphere", test::sphere_mesh(Vec3(1, 2, 3), 1.0), Vec3(0.8, 0.1, 0.1)}});
}

TEST(Render, BackgroundWhereNothingIsObjectWhereItMustBe) {
  const Scene scene = red_sphere();
  const Camera cam = frame_camera(scene.framing_points(), View::isometric(),
                                  Projection::perspective, kW, kH, 0.2);
  const Image img = render(scene, cam, small_options());
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  for (auto [x, y] : {std::pair{0, 0}, {kW - 1, 0}, {0, kH - 1}, {kW - 1, kH - 1}})
    EXPECT_EQ(img.at(x, y), (std::array<std::uint8_t, 4>{255, 255, 255, 255})) << x << "," << y;
  const auto [cx, cy] = pixel_of(cam, Vec3(1, 2, 3));
  const auto p = img.at(cx, cy);
  EXPECT_GT(p[0], p[1] + 40);  // red part
  EXPECT_GT(p[0], p[2] + 40);
  EXPECT_EQ(p[3], 255);
}

TEST(Render, EveryNamedViewFramesTheObject) {
  const Scene scene = red_sphere();
  for (const char* name : {"isometric", "front", "side", "top"})
    for (Projection proj : {Projection::perspective, Projection::orthographic}) {
      const Camera cam = frame_camera(scene.framing_points(), View::named(name), proj, kW, kH);
      const Image img = render(scene, cam, small_options());
      const auto [cx, cy] = pixel_of(cam, Vec3(1, 2, 3));
      EXPECT_NEAR(cx, kW / 2, 1) << name;
      EXPECT_NEAR(cy, kH / 2, 1) << name;
      EXPECT_LT(img.at(cx, cy)[1], 128) << name;  // not the white background
      EXPECT_EQ(img.at(0, 0)[1], 255) << name;
    }
  EXPECT_THROW(View::named("oblique"), core::InputError);
}

// A box standing on a ground plane, seen from the top, lit from +x (camera right): the box's
// shadow falls on the ground toward −x.
struct BoxOnGround {
  Scene scene{{{"ground", test::box_mesh(Vec3(-4, -3, -0.1), Vec3(4, 3, 0)), Vec3(0.8, 0.8, 0.8)},
               {"box", test::box_mesh(Vec3(-0.5, -0.5, 0), Vec3(0.5, 0.5, 1)), Vec3(0.3, 0.5, 0.8)}}};
  Camera camera = frame_camera(scene.framing_points(), View::top(), Projection::orthographic, kW, kH);
  RenderOptions options() const {
    RenderOptions o = small_options();
    o.light_direction = Vec3(1, 0, 1);  // 45° from the zenith toward +x
    o.light_radius_deg = 2;
    o.ao_samples = 0;
    o.silhouettes = o.creases = false;
    return o;
  }
};

TEST(Render, ShadowIsDarkerThanLitGround) {
  const BoxOnGround s;
  RenderOptions o = s.options();
  const Image shadowed = render(s.scene, s.camera, o);
  o.shadows = false;
  const Image unshadowed = render(s.scene, s.camera, o);
  // The top edge at x = −0.5, height 1, throws its shadow to x = −1.5 on the ground.
  const auto [sx, sy] = pixel_of(s.camera, Vec3(-1.0, 0, 0));
  const auto [lx, ly] = pixel_of(s.camera, Vec3(1.5, 0, 0));
  const auto [fx, fy] = pixel_of(s.camera, Vec3(-2.5, 0, 0));
  EXPECT_LT(shadowed.luminance(sx, sy) + 0.1, shadowed.luminance(lx, ly));
  EXPECT_LT(shadowed.luminance(sx, sy) + 0.1, shadowed.luminance(fx, fy));
  EXPECT_NEAR(shadowed.luminance(lx, ly), unshadowed.luminance(lx, ly), 1e-9);
  EXPECT_LT(shadowed.luminance(sx, sy) + 0.1, unshadowed.luminance(sx, sy));
}

TEST(Render, AmbientOcclusionDarkensTheFootOfTheBox) {
  const BoxOnGround s;
  RenderOptions o = s.options();
  o.shadows = false;
  o.ao_samples = 16;
  o.ao_radius = 0.2;
  const Image img = render(s.scene, s.camera, o);
  const auto [nx, ny] = pixel_of(s.camera, Vec3(0, 0.65, 0));  // beside the box
  const auto [fx, fy] = pixel_of(s.camera, Vec3(0, 2.5, 0));   // open ground
  EXPECT_LT(img.luminance(nx, ny) + 0.03, img.luminance(fx, fy));
}

TEST(Render, SameSeedSameImageWhateverTheThreads) {
  const BoxOnGround s;
  RenderOptions o = small_options();
  o.ao_samples = 2;  // noisy, so that the seed shows
  const Image a = render(s.scene, s.camera, o);
  const Image b = render(s.scene, s.camera, o);
  EXPECT_TRUE(a == b);
  o.threads = 1;
  EXPECT_TRUE(render(s.scene, s.camera, o) == a);
  o.threads = 2;
  o.seed = 2;
  EXPECT_FALSE(render(s.scene, s.camera, o) == a);
}

// The listener hears the fraction done once a tile (from whichever thread finished it): sorted,
// the n fractions heard are 1/n, 2/n … 1. Listening changes no pixel.
TEST(Render, ProgressHearsEveryTileOnceAndLeavesTheImageAlone) {
  const Scene scene = red_sphere();
  const Camera cam = frame_camera(scene.framing_points(), View::isometric(),
                                  Projection::perspective, kW, kH, 0.2);
  RenderOptions o = small_options();
  const Image unheard = render(scene, cam, o);
  std::mutex mutex;
  std::vector<double> heard;
  o.progress = [&](double fraction) {
    std::lock_guard lock(mutex);
    heard.push_back(fraction);
  };
  EXPECT_TRUE(render(scene, cam, o) == unheard);
  ASSERT_GT(heard.size(), 1u);
  std::sort(heard.begin(), heard.end());
  const double n = double(heard.size());
  for (std::size_t k = 0; k < heard.size(); ++k) EXPECT_DOUBLE_EQ(heard[k], double(k + 1) / n) << k;
}

TEST(Render, TransparentBackgroundHasZeroAlphaWhereNothingIs) {
  const Scene scene = red_sphere();
  const Camera cam = frame_camera(scene.framing_points(), View::front(), Projection::perspective,
                                  kW, kH, 0.2);
  RenderOptions o = small_options();
  o.background = Background::transparent;
  const Image img = render(scene, cam, o);
  EXPECT_TRUE(img.has_alpha);
  EXPECT_EQ(img.at(0, 0)[3], 0);
  EXPECT_EQ(img.at(kW - 1, kH - 1)[3], 0);
  const auto [cx, cy] = pixel_of(cam, Vec3(1, 2, 3));
  EXPECT_EQ(img.at(cx, cy)[3], 255);

  const auto path = std::filesystem::temp_directory_path() /
                    ("screwmesh-raytrace-alpha-" + std::to_string(::getpid()) + ".png");
  write_png(img, path);
  const Image back = read_png(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(back.has_alpha);
  EXPECT_TRUE(back.rgba == img.rgba);
}

TEST(Render, SilhouetteOutlinesTheSphere) {
  const Scene scene({{"sphere", test::sphere_mesh(Vec3::Zero(), 1.0), Vec3(0.9, 0.9, 0.9)}});
  const Camera cam = frame_camera(scene.framing_points(), View::front(), Projection::orthographic,
                                  kW, kH, 0.1);
  RenderOptions o = small_options();
  o.shadows = false;
  o.ao_samples = 0;
  const auto darkest_on_rim = [&](const Image& img) {
    // Along the row through the centre, the pixels around the sphere's right rim.
    const auto [rx, ry] = pixel_of(cam, Vec3(1, 0, 0));
    double lo = 1;
    for (int x = rx - 2; x <= rx + 2; ++x) lo = std::min(lo, img.luminance(x, ry));
    return lo;
  };
  EXPECT_LT(darkest_on_rim(render(scene, cam, o)), 0.35);
  o.silhouettes = false;
  EXPECT_GT(darkest_on_rim(render(scene, cam, o)), 0.5);
}

TEST(Render, LinesAreDrawnAsTubes) {
  Polyline axis{{Vec3(-1, 0, 0), Vec3(0, 0, 0.2), Vec3(1, 0, 0)}, Vec3(0.1, 0.2, 0.9), 0.05, {}};
  const Scene scene({}, {axis});
  EXPECT_EQ(scene.segment_count(), 2u);
  const Camera cam = frame_camera(scene.framing_points(), View::front(), Projection::orthographic,
                                  kW, kH);
  RenderOptions o = small_options();
  o.silhouettes = false;
  const Image img = render(scene, cam, o);
  const auto [x, y] = pixel_of(cam, Vec3(-0.5, 0, 0.1));
  const auto p = img.at(x, y);
  EXPECT_GT(p[2], p[0] + 30);  // blue line
  const auto [bx, by] = pixel_of(cam, Vec3(0, 0, -0.3));
  EXPECT_EQ(img.at(bx, by)[0], 255);  // below the kink: background
}

TEST(Render, EmptySceneIsAllBackground) {
  const Scene scene({});
  const Camera cam = frame_camera(scene.framing_points(), View::isometric(),
                                  Projection::perspective, kW, kH);
  const Image img = render(scene, cam, small_options());
  for (std::size_t i = 0; i < img.rgba.size(); ++i) ASSERT_EQ(img.rgba[i], 255) << i;
}

TEST(Render, BadInputNamesTheField) {
  core::Part bad{"part", test::box_mesh(Vec3::Zero(), Vec3::Ones()), Vec3(0.5, 0.5, 0.5)};
  bad.mesh.triangles[3][1] = 99;
  try {
    Scene s({bad});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "parts[0].mesh.triangles[3]");
  }
  try {
    Scene s({}, {Polyline{{Vec3::Zero()}, Vec3(0.1, 0.1, 0.1), 0, {}}});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "lines[0].points");
  }
  const Scene scene = red_sphere();
  RenderOptions o = small_options();
  o.width = 0;
  EXPECT_THROW(render(scene, Camera::perspective(Vec3(5, 5, 5), Vec3::Zero(), Vec3::UnitZ(), 30, 1), o),
               core::InputError);
}

TEST(Png, FailedWriteLeavesNoFile) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("screwmesh-raytrace-png-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Image img(3, 2, false);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = std::uint8_t(40 * i);
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  write_png(img, dir / "ok.png");
  const Image back = read_png(dir / "ok.png");
  EXPECT_FALSE(back.has_alpha);
  EXPECT_TRUE(back.rgba == img.rgba);
  EXPECT_THROW(write_png(img, dir / "missing" / "x.png"), core::OutputError);
  EXPECT_THROW(write_png(Image{}, dir / "empty.png"), core::OutputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.png"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);  // ok.png, and no temporary left behind
  std::filesystem::remove_all(dir);
}

// A file that is no PNG is bad input naming the file: exit 2 and one line, as the command line
// and Python's read_image (screwmesh.InputError) report it.
TEST(Png, UnreadableFileIsBadInputNamingIt) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("screwmesh-raytrace-png-bad-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "not.png";
  std::ofstream(path) << "GIF89a\n";
  try {
    (void)read_png(path);
    FAIL() << "read a file that is no PNG";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, path.string());
    EXPECT_EQ(core::exit_code(e), 2);
    const std::string line = core::one_line(e.what(), core::exit_code(e));
    EXPECT_EQ(line.rfind(path.string() + ": cannot read PNG: ", 0), 0u) << line;
    EXPECT_EQ(line.find('\n'), std::string::npos);
  }
  EXPECT_THROW((void)read_png(dir / "missing.png"), core::InputError);
  std::filesystem::remove_all(dir);
}

// A box sliding along x past a fixed sphere: one camera for all frames, so the sphere stays on
// its pixel while the box moves across the picture.
TEST(Sequence, FramesShareOneCamera) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("screwmesh-raytrace-seq-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<Figure> frames;
  for (int k = 0; k < 3; ++k) {
    Figure f;
    f.parts.push_back({"sphere", test::sphere_mesh(Vec3(0, 0, 2), 0.5), Vec3(0.8, 0.1, 0.1)});
    const double x = -3.0 + 3.0 * k;
    f.parts.push_back({"box", test::box_mesh(Vec3(x - 0.5, -0.5, -0.5), Vec3(x + 0.5, 0.5, 0.5)),
                       Vec3(0.1, 0.2, 0.8)});
    f.view = View::front();
    f.options = small_options();
    frames.push_back(f);
  }
  const Camera cam = frame_sequence(frames);
  const auto paths = write_sequence(frames, dir, "slide");
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[1].filename(), "slide-0001.png");
  const auto [sx, sy] = pixel_of(cam, Vec3(0, 0, 2));
  for (int k = 0; k < 3; ++k) {
    const Image img = read_png(paths[std::size_t(k)]);
    const auto s = img.at(sx, sy);
    EXPECT_GT(s[0], s[2] + 40) << k;  // the red sphere, in every frame
    const auto [bx, by] = pixel_of(cam, Vec3(-3.0 + 3.0 * k, 0, 0));
    const auto b = img.at(bx, by);
    EXPECT_GT(b[2], b[0] + 40) << k;  // the blue box where frame k has it
    const auto [ex, ey] = pixel_of(cam, Vec3(-3.0 + 3.0 * ((k + 1) % 3), 0, 0));
    EXPECT_EQ(img.at(ex, ey)[0], 255) << k;  // and not where another frame has it
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
