// The presets' labels and legends (issue 17): every named line and point of every preset is
// labelled with the paper's name, inside the image, next to its object, clear of every other
// label and of the legend; both can be turned off.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "screwmesh/figures/perez_gracia_figures.h"
#include "screwmesh/figures/ramahi_tokad_figures.h"
#include "simple_meshes.h"
#include "tsai_roth_figure_data.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::figures;
using namespace screwmesh::raytrace;
using geom::Vec3;

// Tsai and Roth's task, with stand-ins for the link solids: a small box at each foot of the build
// pose, named and coloured as the run's.
struct TsaiRoth : test::TsaiRoth {
  geom::BennettPose pose = linkage.at(linkage.reference_angle);
  std::vector<core::Part> links() const {
    std::vector<core::Part> out;
    const FigurePalette palette;
    for (int i = 0; i < 4; ++i) {
      const Vec3 d = Vec3::Constant(0.05 * reach);
      out.push_back({"link-" + std::to_string(i + 1), test::box_mesh(pose.feet[i] - d, pose.feet[i] + d),
                     palette.links[i]});
    }
    return out;
  }
};

core::TriangleMesh fsc_grid(const geom::FiniteScrewCylindroid& c, const FscRanges& r, int na, int nt) {
  return test::grid_mesh(na, nt, [&](int i, int j) {
    return c.surface_point(r.alpha0 + (r.alpha1 - r.alpha0) * i / na, r.t0 + (r.t1 - r.t0) * j / nt);
  });
}

// Every preset that names things, at the size the samples render it.
std::vector<Figure> presets_of_the_papers() {
  const TsaiRoth t;
  std::vector<Figure> out = {
      constraint_manifold_figure(t.linkage, t.c, t.surface(), t.reach),
      two_screw_cylindroid_figure(t.c, t.surface(), t.reach),
      principal_axes_figure(t.c, t.surface(), t.reach),
      tetrahedron_figure(t.pose, t.c, {}, t.reach),
      joint_axes_and_screws_figure(t.pose, t.c, t.reach),
      bennett_linkage_figure(t.pose, t.links(), t.c, t.reach),
      linkage_cylindroid_figure(t.pose, t.c, t.surface(), {}, t.reach),
      linkage_cylindroid_figure(t.pose, t.c, t.surface(), t.links(), t.reach),
  };
  const auto rt = ramahi_tokad_example1();
  out.push_back(ramahi_tokad_figure2(rt, fsc_grid(rt, {}, 120, 24)));
  for (Figure& f : out) {
    f.options.width = 1280;
    f.options.height = 720;
    f.options.threads = 2;
  }
  return out;
}

// Distance from (x, y) to the segment (a, b) in pixels.
double to_segment(double x, double y, double ax, double ay, double bx, double by) {
  const double vx = bx - ax, vy = by - ay, len2 = vx * vx + vy * vy;
  const double t = len2 > 0 ? std::clamp(((x - ax) * vx + (y - ay) * vy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x - ax - t * vx, y - ay - t * vy);
}

std::pair<double, double> pixel(const Camera& cam, const Vec3& p, const Figure& f) {
  double sx, sy, d;
  cam.project(p, sx, sy, d);
  return {0.5 * (sx + 1) * f.options.width, 0.5 * (1 - sy) * f.options.height};
}

// Distance in pixels from a box to a point (0 inside).
double box_distance(const PixelBox& b, double x, double y) {
  return std::hypot(std::max({b.x0 - x, 0.0, x - b.x1}), std::max({b.y0 - y, 0.0, y - b.y1}));
}

TEST(FigureLabels, EveryPresetLabelsItsNamedObjectsInsideNextToThemAndApart) {
  for (const Figure& f : presets_of_the_papers()) {
    SCOPED_TRACE(f.name);
    const Camera cam = frame_figure(f);
    const AnnotationLayout layout = layout_annotations(f, cam);
    std::size_t named = f.marks.size();
    for (const Polyline& l : f.lines) named += !l.label.empty();
    EXPECT_GT(named, 0u);
    EXPECT_TRUE(layout.unplaced.empty()) << layout.unplaced.front();
    EXPECT_EQ(layout.labels.size(), named);
    EXPECT_EQ(layout.legend.size(), f.legend.size());
    EXPECT_TRUE(layout.legend_box.inside(layout.width, layout.height));
    const double em = layout.font_px;
    for (std::size_t i = 0; i < layout.labels.size(); ++i) {
      const PlacedLabel& l = layout.labels[i];
      SCOPED_TRACE(l.text);
      EXPECT_TRUE(l.box.inside(f.options.width, f.options.height));
      EXPECT_FALSE(l.box.overlaps(layout.legend_box));
      for (std::size_t j = i + 1; j < layout.labels.size(); ++j) EXPECT_FALSE(l.box.overlaps(layout.labels[j].box));
      // Next to its object: the anchor lies on the object's projection, the box within 5 em of it.
      if (l.line >= 0) {
        const auto& pts = f.lines[std::size_t(l.line)].points;
        const auto [ax, ay] = pixel(cam, pts.front(), f);
        const auto [bx, by] = pixel(cam, pts.back(), f);
        EXPECT_LT(to_segment(l.anchor_x, l.anchor_y, ax, ay, bx, by), 1.0);
        EXPECT_EQ(l.text, f.lines[std::size_t(l.line)].label);
      }
      EXPECT_LT(box_distance(l.box, l.anchor_x, l.anchor_y), 5.0 * em);
      EXPECT_EQ(l.leader, box_distance(l.box, l.anchor_x, l.anchor_y) > 0.5 * em);
    }
  }
}

TEST(FigureLabels, NamesAreThePapers) {
  const auto labels = [](const Figure& f) {
    std::set<std::string> out;
    for (const Polyline& l : f.lines)
      if (!l.label.empty()) out.insert(l.label);
    for (const Mark& m : f.marks) out.insert(m.label);
    return out;
  };
  const TsaiRoth t;
  using S = std::set<std::string>;
  EXPECT_EQ(labels(joint_axes_and_screws_figure(t.pose, t.c, t.reach)),
            (S{"G<sub>1</sub>", "W<sub>1</sub>", "G<sub>2</sub>", "W<sub>2</sub>", "S<sub>12</sub>", "S<sub>13</sub>",
               "p<sub>max</sub> axis", "p<sub>min</sub> axis", "nodal line"}));
  EXPECT_EQ(labels(bennett_linkage_figure(t.pose, {}, t.c, t.reach)), (S{"joint 1", "joint 2", "joint 3", "joint 4"}));
  EXPECT_EQ(labels(two_screw_cylindroid_figure(t.c, t.surface(), t.reach)),
            (S{"S<sub>A</sub>", "S<sub>B</sub>", "nodal line"}));
  const auto rt = ramahi_tokad_example1();
  EXPECT_EQ(labels(ramahi_tokad_figure2(rt, {})),
            (S{"Y<sub>1</sub>", "Y<sub>2</sub>", "nodal line", "℘<sub>max</sub>", "℘<sub>min</sub>"}));
}

TEST(FigureLabels, OffInTheSpecMeansNoTextAtAll) {
  Figure f = presets_of_the_papers()[4];
  f.options.width = 320;
  f.options.height = 180;
  f.text.font_pt = 4;
  const Image with = render_figure(f);
  f.text.labels = false;
  const Image without_labels = render_figure(f);
  f.text.legend = false;
  const Image plain = render_figure(f);
  const AnnotationLayout none = layout_annotations(f, frame_figure(f));
  EXPECT_TRUE(none.labels.empty());
  EXPECT_TRUE(none.legend.empty());
  EXPECT_FALSE(with == without_labels);
  EXPECT_FALSE(without_labels == plain);
  // The text is drawn the same way every time.
  f.text.labels = f.text.legend = true;
  EXPECT_EQ(render_figure(f), with);
}

}  // namespace
