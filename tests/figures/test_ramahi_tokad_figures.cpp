// Ramahi-Tokad's Example 1 and the preset of its Figure 2: the right geometry in the right place.
#include <gtest/gtest.h>

#include "screwmesh/figures/ramahi_tokad_figures.h"
#include "screwmesh/geom/vec.h"
#include "simple_meshes.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::figures;
using namespace screwmesh::raytrace;
using geom::Vec3;

// A plain grid mesh of FSC(α, t) (what the mesh module would hand over, without its checks).
core::TriangleMesh fsc_grid(const geom::FiniteScrewCylindroid& c, const FscRanges& r, int na, int nt) {
  return test::grid_mesh(na, nt, [&](int i, int j) {
    return c.surface_point(r.alpha0 + (r.alpha1 - r.alpha0) * i / na, r.t0 + (r.t1 - r.t0) * j / nt);
  });
}

TEST(PaperFigures, RamahiTokadExample1HasThePrintedParameters) {
  const auto c = ramahi_tokad_example1();
  EXPECT_NEAR(c.d(), 8.0, 1e-4);
  EXPECT_NEAR(c.h(), 2.0, 1e-4);
  EXPECT_NEAR(c.beta(), M_PI / 3, 1e-5);
}

TEST(PaperFigures, RamahiTokadFigure2DrawsTheNodalLineAndPrincipalAxes) {
  const auto c = ramahi_tokad_example1();
  const FscRanges r;
  Figure f = ramahi_tokad_figure2(c, fsc_grid(c, r, 120, 24), r, 16);
  ASSERT_EQ(f.parts.size(), 1u);
  ASSERT_EQ(f.lines.size(), 16u + 3u);
  const geom::Line nodal = c.nodal_line();
  const Polyline& n = f.lines[16];
  for (const Vec3& p : n.points) EXPECT_LT(nodal.distance_to(p), 1e-9);
  // The principal axes meet the nodal line at the centre, at right angles.
  const Polyline &a = f.lines[17], &b = f.lines[18];
  const geom::Line la = geom::Line::from_point_direction(a.points[0], a.points[1] - a.points[0]);
  const geom::Line lb = geom::Line::from_point_direction(b.points[0], b.points[1] - b.points[0]);
  EXPECT_LT(la.distance_to(c.centre()), 1e-9);
  EXPECT_LT(lb.distance_to(c.centre()), 1e-9);
  EXPECT_NEAR(la.direction.dot(lb.direction), 0, 1e-9);
  EXPECT_NEAR(la.direction.dot(nodal.direction), 0, 1e-9);
  // Every generator runs from t = −6 to 6: 12 long, and lies on the surface's generator.
  for (int k = 0; k < 16; ++k) EXPECT_NEAR((f.lines[k].points[1] - f.lines[k].points[0]).norm(), 12, 1e-9);

  f.options.width = 64;
  f.options.height = 48;
  f.options.threads = 2;
  const Camera cam = frame_figure(f);
  const Image img = render_figure(f);
  EXPECT_EQ(img.at(0, 0)[0], 255);
  EXPECT_EQ(img.at(63, 47)[0], 255);
  double sx, sy, depth;
  cam.project(c.centre(), sx, sy, depth);
  const int x = int((sx + 1) * 32), y = int((1 - sy) * 24);
  EXPECT_LT(img.luminance(x, y), 0.9);  // the cylindroid (or the lines on it), not background
}

TEST(PaperFigures, RamahiTokadFigure2DrawsNoLineAlongTheSlit) {
  // α stops 0.001 short of ±π: a slit rays could slip through, which the silhouette pass drew
  // as a dotted line along the boundary generator. Along it the surface must read as on either
  // side of it: no pixel of the slit's generator darker than the surface a little beside it.
  const auto c = ramahi_tokad_example1();
  const FscRanges r;
  Figure f = ramahi_tokad_figure2(c, fsc_grid(c, r, 240, 48), r, 16);
  f.text.labels = f.text.legend = false;
  f.options.width = 960;
  f.options.height = 540;
  f.options.threads = 2;
  const Camera cam = frame_figure(f);
  const Image img = render_figure(f);
  const auto pixel = [&](const Vec3& p) {
    double sx, sy, d;
    cam.project(p, sx, sy, d);
    return std::pair<int, int>{int((sx + 1) * 0.5 * img.width), int((1 - sy) * 0.5 * img.height)};
  };
  int checked = 0;
  // The half t > 0, in front (t < 0 runs along the top, among the generators' tubes), clear of
  // the nodal line's tube.
  for (double t = 1.0; t <= 5.5; t += 0.025) {
    const auto [x, y] = pixel(c.surface_point(r.alpha1, t));
    const auto [bx, by] = pixel(c.surface_point(r.alpha1 - 0.05, t));
    if (x < 1 || y < 1 || x >= img.width - 1 || y >= img.height - 1) continue;
    double darkest = 1;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) darkest = std::min(darkest, img.luminance(x + dx, y + dy));
    EXPECT_GT(darkest, img.luminance(bx, by) - 0.12) << "t " << t << " at " << x << "," << y;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
