// Perez Gracia's figure presets on Tsai and Roth's task (Perez Gracia 5.3.1): the lines lie where
// the kinematics put them, and the small images show them where the camera projects them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/figures/perez_gracia_figures.h"
#include "screwmesh/raytrace/png.h"
#include "simple_meshes.h"
#include "tsai_roth_figure_data.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::figures;
using namespace screwmesh::raytrace;
using geom::Vec3;

constexpr double kDeg = M_PI / 180.0;

using test::TsaiRoth;

geom::Line line_of(const Polyline& l) {
  return geom::Line::from_point_direction(l.points.front(), l.points.back() - l.points.front());
}

// The geometry's picture without labels or legend: these tests probe line pixels near the
// lines' ends, where the labels go (their own tests: test_figure_labels.cpp).
void unlabelled(Figure& f) { f.text.labels = f.text.legend = false; }

RenderOptions small(int w, int h) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.threads = 2;
  return o;
}

// The pixel (column, row) where p lands.
std::pair<int, int> pixel_of(const Camera& cam, const Vec3& p, int w, int h) {
  double sx, sy, depth;
  cam.project(p, sx, sy, depth);
  return {int((sx + 1) * 0.5 * w), int((1 - sy) * 0.5 * h)};
}

// The most `channel`-dominated pixel of the 3×3 block around (x, y): that channel minus the
// larger of the two others (the tube may be a pixel off the projected centre line).
int dominance(const Image& img, int x, int y, int channel) {
  int best = -255;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const auto p = img.at(std::clamp(x + dx, 0, img.width - 1), std::clamp(y + dy, 0, img.height - 1));
      best = std::max(best, int(p[channel]) - std::max(int(p[(channel + 1) % 3]), int(p[(channel + 2) % 3])));
    }
  return best;
}

TEST(PerezGraciaFigures, CouplerScrewAxesRuleTheLinkagesCylindroid) {
  // Huang's theorem (Perez Gracia §2.5.2): the coupler's displacement screws from the build pose
  // are generators of the cylindroid of S12 and S13: they meet its nodal line at right angles and
  // satisfy eq. (3.24).
  const TsaiRoth t;
  const auto axes = coupler_screw_axes(t.linkage, t.c, t.reach, 12, Vec3::Zero(), 0.01);
  ASSERT_EQ(axes.size(), 12u);
  const geom::Line nodal = t.c.nodal_line();
  for (const Polyline& a : axes) {
    const geom::Line l = line_of(a);
    EXPECT_NEAR(l.direction.dot(nodal.direction), 0.0, 1e-9);
    const Vec3 mid = 0.5 * (a.points[0] + a.points[1]);
    EXPECT_LT(nodal.distance_to(mid), 1e-9);
    for (const Vec3& p : {a.points[0], mid, a.points[1]})
      EXPECT_NEAR(t.c.canonical_residual(p) / std::pow(t.reach, 3), 0.0, 1e-9);
    EXPECT_NEAR((a.points[1] - a.points[0]).norm(), 2 * t.reach, 1e-9);
  }
  // Twelve steps over the cycle sweep the whole surface: the generators' orientations spread
  // over more than a half turn of the nodal line's pencil.
  double lo = 1, hi = -1;
  for (const Polyline& a : axes) {
    const double c = line_of(a).direction.dot(t.c.max_axis_direction());
    lo = std::min(lo, std::abs(c));
    hi = std::max(hi, std::abs(c));
  }
  EXPECT_LT(lo, 0.3);
  EXPECT_GT(hi, 0.95);
}

TEST(PerezGraciaFigures, TwoScrewFigureDrawsSASBAndTheirCommonNormal) {
  const TsaiRoth t;
  const Figure f = two_screw_cylindroid_figure(t.c, t.surface(), t.reach);
  ASSERT_EQ(f.parts.size(), 1u);
  ASSERT_EQ(f.lines.size(), 3u);
  for (const Vec3& p : f.lines[0].points) EXPECT_LT(t.c.screw_a.axis.distance_to(p), 1e-9);
  for (const Vec3& p : f.lines[1].points) EXPECT_LT(t.c.screw_b.axis.distance_to(p), 1e-9);
  // The nodal segment is on the nodal line and reaches past both feet of the common normal.
  const Polyline& n = f.lines[2];
  const Vec3 z = t.c.nodal_direction();
  for (const Vec3& p : n.points) EXPECT_LT(t.c.nodal_line().distance_to(p), 1e-9);
  for (const Vec3& foot : {t.c.foot_a, t.c.foot_b}) {
    EXPECT_LT(z.dot(n.points[0] - foot), 0.0);
    EXPECT_GT(z.dot(n.points[1] - foot), 0.0);
  }
}

TEST(PerezGraciaFigures, PrincipalAxesAtRightAnglesShowInTheirColours) {
  const TsaiRoth t;
  Figure f = principal_axes_figure(t.c, t.surface(), t.reach);
  ASSERT_EQ(f.lines.size(), 3u);
  const geom::Line amax = line_of(f.lines[0]), amin = line_of(f.lines[1]);
  EXPECT_NEAR(amax.direction.dot(amin.direction), 0.0, 1e-12);
  EXPECT_NEAR(amax.direction.dot(t.c.nodal_direction()), 0.0, 1e-12);
  EXPECT_LT(amax.distance_to(t.c.centre()), 1e-12);
  EXPECT_LT(amin.distance_to(t.c.centre()), 1e-12);
  // Eq. (3.16): the axes carry the extreme pitches.
  EXPECT_NEAR(std::abs(amax.direction.dot(t.c.max_pitch_axis().axis.direction)), 1.0, 1e-12);

  const int w = 480, h = 360;
  f.options = small(w, h);
  unlabelled(f);
  const Camera cam = frame_figure(f);
  const Image img = render_figure(f);
  for (auto [x, y] : {std::pair{0, 0}, {w - 1, 0}, {0, h - 1}, {w - 1, h - 1}})
    EXPECT_EQ(img.at(x, y), (std::array<std::uint8_t, 4>{255, 255, 255, 255})) << x << "," << y;
  // Beyond the surface's edge (t = 1.05 reach) each axis is alone in front of the background.
  const auto [rx, ry] = pixel_of(cam, t.c.centre() + 1.05 * t.reach * t.c.max_axis_direction(), w, h);
  EXPECT_GT(dominance(img, rx, ry, 0), 60);  // red: P_max
  const auto [bx, by] = pixel_of(cam, t.c.centre() + 1.05 * t.reach * t.c.min_axis_direction(), w, h);
  EXPECT_GT(dominance(img, bx, by, 2), 60);  // blue: P_min
  // The centre shows the figure (surface and lines), not the background.
  const auto [cx, cy] = pixel_of(cam, t.c.centre(), w, h);
  EXPECT_LT(img.luminance(cx, cy), 0.9);
}

TEST(PerezGraciaFigures, ShadowsOnlyDarkenAndTheSameSeedGivesTheSameImage) {
  const TsaiRoth t;
  Figure f = constraint_manifold_figure(t.linkage, t.c, t.surface(), t.reach);
  f.options = small(200, 150);
  const Image lit = render_figure(f);
  EXPECT_TRUE(render_figure(f) == lit);
  f.options.shadows = false;
  const Image unshadowed = render_figure(f);
  int darker = 0;
  for (int y = 0; y < lit.height; ++y)
    for (int x = 0; x < lit.width; ++x) {
      EXPECT_LE(lit.luminance(x, y), unshadowed.luminance(x, y) + 1e-9) << x << "," << y;
      darker += lit.luminance(x, y) + 0.1 < unshadowed.luminance(x, y);
    }
  EXPECT_GT(darker, 100);  // the surface's fold shadows itself
}

TEST(PerezGraciaFigures, JointsAtTheVerticesOfTheTetrahedron) {
  const TsaiRoth t;
  const geom::BennettPose pose = t.linkage.at(t.linkage.reference_angle);
  const Figure f = tetrahedron_figure(pose, t.c, {}, t.reach);
  ASSERT_EQ(f.lines.size(), 4u + 6u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(pose.axes[i].distance_to(f.lines[i].points[0]), 1e-9);
    EXPECT_LT(pose.axes[i].distance_to(f.lines[i].points[1]), 1e-9);
  }
  // The six edges join every pair of feet once; the four links are the common normals, at right
  // angles to both of their joints' axes.
  std::set<std::pair<int, int>> pairs;
  for (std::size_t e = 4; e < f.lines.size(); ++e) {
    int ends[2];
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 4; ++i)
        if ((f.lines[e].points[k] - pose.feet[i]).norm() < 1e-12) ends[k] = i;
    pairs.insert({std::min(ends[0], ends[1]), std::max(ends[0], ends[1])});
    if ((ends[1] - ends[0] + 4) % 4 == 1) {
      const Vec3 d = f.lines[e].points[1] - f.lines[e].points[0];
      EXPECT_NEAR(d.normalized().dot(pose.axes[ends[0]].direction), 0.0, 1e-9);
      EXPECT_NEAR(d.normalized().dot(pose.axes[ends[1]].direction), 0.0, 1e-9);
    }
  }
  EXPECT_EQ(pairs.size(), 6u);
}

TEST(PerezGraciaFigures, JointAxesAndScrewsFigureShowsBothDyadsAndS12S13) {
  const TsaiRoth t;
  const geom::BennettPose pose = t.linkage.at(t.linkage.reference_angle);
  const Figure f = joint_axes_and_screws_figure(pose, t.c, t.reach);
  ASSERT_EQ(f.lines.size(), 4u + 2u + 3u);
  // Joint axes as synthesised: G and W of dyad 1, V and H of dyad 2 (up to sense).
  const auto same = [](const geom::Line& a, const Polyline& l) {
    return a.distance_to(l.points[0]) < 1e-7 && a.distance_to(l.points[1]) < 1e-7;
  };
  EXPECT_TRUE(same(t.syn.dyads[0].world.fixed_axis, f.lines[0]));
  EXPECT_TRUE(same(t.syn.dyads[0].world.moving_axis, f.lines[1]));
  EXPECT_TRUE(same(t.syn.dyads[1].world.moving_axis, f.lines[2]));
  EXPECT_TRUE(same(t.syn.dyads[1].world.fixed_axis, f.lines[3]));
  EXPECT_LT(t.syn.relative_screws[0].axis_line().distance_to(f.lines[4].points[0]), 1e-9);
  EXPECT_LT(t.syn.relative_screws[1].axis_line().distance_to(f.lines[5].points[1]), 1e-9);
  // Seen from the principal frame: 20° above the plane of the principal axes.
  EXPECT_NEAR(f.view.toward_eye.dot(t.c.nodal_direction()), std::sin(20 * kDeg), 1e-12);
}

// The linkage through its cycle: one camera, on which the fixed joint G stays put while the
// coupler moves.
TEST(PerezGraciaFigures, LinkageSequenceMovesTheCouplerUnderOneCamera) {
  const TsaiRoth t;
  const int w = 160, h = 120;
  std::vector<Figure> frames;
  for (int k = 0; k < 3; ++k) {
    Figure f = bennett_linkage_figure(t.linkage.at(t.linkage.reference_angle + 2 * M_PI * k / 3), {}, t.c, t.reach);
    f.options = small(w, h);
    unlabelled(f);
    frames.push_back(f);
  }
  const auto dir = std::filesystem::temp_directory_path() / ("screwmesh-pg-seq-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto paths = write_sequence(frames, dir, "bennett");
  ASSERT_EQ(paths.size(), 3u);
  std::vector<Image> img;
  for (const auto& p : paths) img.push_back(read_png(p));
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(img[0] == img[1]);
  EXPECT_FALSE(img[1] == img[2]);
  EXPECT_FALSE(img[0] == img[2]);
  const Camera cam = frame_sequence(frames);
  const geom::BennettPose p0 = t.linkage.at(t.linkage.reference_angle);
  const auto [gx, gy] = pixel_of(cam, p0.feet[0] + 0.9 * t.reach * p0.axes[0].direction, w, h);
  for (const Image& i : img) EXPECT_LT(i.luminance(gx, gy), 0.6);  // G's dark tube in every frame
  // The moving joint W leaves its first place: at least one later frame shows background there.
  const auto [wx, wy] = pixel_of(cam, p0.feet[1] + 0.9 * t.reach * p0.axes[1].direction, w, h);
  EXPECT_LT(img[0].luminance(wx, wy), 0.6);
  EXPECT_GT(std::max(img[1].luminance(wx, wy), img[2].luminance(wx, wy)), 0.9);
}

// Issue 17: the presets whose cylindroid hid what they show draw it see-through; the others opaque.
TEST(PerezGraciaFigures, CylindroidIsSeeThroughWhereItWouldHideTheScrewsOrTheLinkage) {
  const TsaiRoth t;
  const geom::BennettPose pose = t.linkage.at(t.linkage.reference_angle);
  const std::vector<core::Part> links = {{"link-1", test::box_mesh(pose.feet[0], pose.feet[0] + Vec3::Constant(0.1)), Vec3(0.7, 0.2, 0.1)}};
  const auto opacity = [](const Figure& f) {
    const auto it = f.opacity.find("cylindroid");
    return it == f.opacity.end() ? 1.0 : it->second;
  };
  EXPECT_LT(opacity(two_screw_cylindroid_figure(t.c, t.surface(), t.reach)), 0.6);              // Fig. 3.1
  EXPECT_LT(opacity(linkage_cylindroid_figure(pose, t.c, t.surface(), links, t.reach)), 0.6);    // Fig. 6.5
  EXPECT_EQ(opacity(linkage_cylindroid_figure(pose, t.c, t.surface(), {}, t.reach)), 1.0);       // Fig. 6.3
  EXPECT_EQ(opacity(principal_axes_figure(t.c, t.surface(), t.reach)), 1.0);                      // Fig. 3.2
}

}  // namespace
