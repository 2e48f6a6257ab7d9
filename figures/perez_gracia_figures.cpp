// Perez Gracia's figures as presets: which lines each draws, and from where it is seen.
#include "screwmesh/figures/perez_gracia_figures.h"

#include <algorithm>
#include <string>
#include <utility>

#include "screwmesh/core/part.h"
#include "screwmesh/figures/cylindroid_view.h"
#include "screwmesh/geom/finite_screw.h"

namespace screwmesh::figures {

using raytrace::Figure;
using raytrace::Polyline;
using raytrace::View;

namespace {

// Tube radii relative to the drawn lines' half length: thin generators, bolder axes.
double thin(double reach) { return 0.005 * reach; }
double bold(double reach) { return 0.01 * reach; }

Polyline through(const Vec3& centre, const Vec3& direction, double half, const Vec3& color,
                 double radius, std::string label = {}) {
  return {{centre - half * direction, centre + half * direction}, color, radius, std::move(label)};
}

using raytrace::LegendEntry;
using Swatch = raytrace::LegendEntry::Swatch;

// The papers' names (Pango markup): the dyads' axes G1, W1 (the fixed and moving joints of the
// first RR dyad) and G2, W2, in the pose's order G, W, V, H (= G1, W1, W2, G2); the joints 1-4
// of the linkage in the same order round the loop.
constexpr const char* kDyadAxis[4] = {"G<sub>1</sub>", "W<sub>1</sub>", "W<sub>2</sub>", "G<sub>2</sub>"};
constexpr const char* kJoint[4] = {"joint 1", "joint 2", "joint 3", "joint 4"};
constexpr const char* kDyad1 = "dyad G<sub>1</sub>W<sub>1</sub>";
constexpr const char* kDyad2 = "dyad G<sub>2</sub>W<sub>2</sub>";
constexpr const char* kMaxAxis = "p<sub>max</sub> axis";
constexpr const char* kMinAxis = "p<sub>min</sub> axis";
constexpr const char* kNodal = "nodal line";

// The opacity of a cylindroid drawn over what it would hide: its shape still reads.
constexpr double kSeeThrough = 0.45;

// The nodal line over the surface's ends z0 ± A (eq. 3.16) and any extra points on it, a little
// beyond, so that it reads as a line even when A is small.
Polyline nodal_segment(const geom::TwoScrewCylindroid& c, double reach, const Vec3& color,
                       std::vector<Vec3> on_it = {}) {
  const Vec3 z = c.nodal_direction(), o = c.centre();
  for (const Vec3& e : c.ends()) on_it.push_back(e);
  double lo = 0, hi = 0;
  for (const Vec3& p : on_it) {
    lo = std::min(lo, z.dot(p - o));
    hi = std::max(hi, z.dot(p - o));
  }
  const double over = std::max(0.15 * (hi - lo), 0.1 * reach);
  return {{o + (lo - over) * z, o + (hi + over) * z}, color, bold(reach), kNodal};
}

// The joint axes G, W, V, H of a pose through their feet, coloured by dyad (G–W, H–V), named
// as the dyads' axes (G1, W1, W2, G2) or as the linkage's joints 1-4; the dyads in the legend.
void add_joint_axes(Figure& f, const geom::BennettPose& pose, double reach, const FigurePalette& palette,
                    bool as_joints = false) {
  for (int i = 0; i < 4; ++i)
    f.lines.push_back(through(pose.feet[i], pose.axes[i].direction, reach,
                              i < 2 ? palette.dyad_1 : palette.dyad_2, bold(reach),
                              as_joints ? kJoint[i] : kDyadAxis[i]));
  f.legend.push_back({kDyad1, palette.dyad_1});
  f.legend.push_back({kDyad2, palette.dyad_2});
}

// The links as lines: the common normals of consecutive joints, between their feet.
void add_link_lines(Figure& f, const geom::BennettPose& pose, double reach, const FigurePalette& palette) {
  for (int i = 0; i < 4; ++i)
    f.lines.push_back({{pose.feet[i], pose.feet[(i + 1) % 4]}, palette.link_line, thin(reach), {}});
  f.legend.push_back({"links (common normals)", palette.link_line});
}

// The generating screws through their feet: S_A, S_B of ch. 3, or (named_as_synthesis) the
// relative screws S12, S13 of a synthesis.
void add_screws(Figure& f, const geom::TwoScrewCylindroid& c, double reach, const FigurePalette& palette,
                bool named_as_synthesis = true) {
  const char* a = named_as_synthesis ? "S<sub>12</sub>" : "S<sub>A</sub>";
  const char* b = named_as_synthesis ? "S<sub>13</sub>" : "S<sub>B</sub>";
  f.lines.push_back(through(c.foot_a, c.screw_a.axis.direction, reach, palette.screw_a, bold(reach), a));
  f.lines.push_back(through(c.foot_b, c.screw_b.axis.direction, reach, palette.screw_b, bold(reach), b));
  f.legend.push_back({std::string("screw ") + a, palette.screw_a});
  f.legend.push_back({std::string("screw ") + b, palette.screw_b});
}

void add_principal_axes(Figure& f, const geom::TwoScrewCylindroid& c, double half,
                        const FigurePalette& palette, double radius) {
  f.lines.push_back(through(c.centre(), c.max_axis_direction(), half, palette.axis_max, radius, kMaxAxis));
  f.lines.push_back(through(c.centre(), c.min_axis_direction(), half, palette.axis_min, radius, kMinAxis));
  f.legend.push_back({std::string("principal ") + kMaxAxis, palette.axis_max});
  f.legend.push_back({std::string("principal ") + kMinAxis, palette.axis_min});
}

void add_surface(Figure& f, core::TriangleMesh surface, const FigurePalette& palette) {
  if (surface.empty()) return;
  f.parts.push_back({"cylindroid", std::move(surface), palette.surface});
  f.legend.push_back({"cylindroid", palette.surface, Swatch::surface});
}

void add_nodal_legend(Figure& f, const FigurePalette& palette) {
  f.legend.push_back({kNodal, palette.nodal_line});
}

// The link solids link-1 … link-4 in the legend, each its own colour.
void add_link_legend(Figure& f) {
  for (const core::Part& p : f.parts)
    if (p.name.rfind("link", 0) == 0) {
      std::string name = p.name;  // "link-1" → "link 1"
      std::replace(name.begin(), name.end(), '-', ' ');
      f.legend.push_back({name, p.color, Swatch::surface});
    }
}

Figure seen_from_principal_frame(const std::string& name, const geom::TwoScrewCylindroid& c) {
  Figure f;
  f.name = name;
  f.view = principal_view(c);
  return f;
}

}  // namespace

View principal_view(const geom::TwoScrewCylindroid& c, double elevation_deg) {
  return cylindroid_view(c.nodal_direction(), c.max_axis_direction(), c.min_axis_direction(),
                         elevation_deg);
}

std::vector<Polyline> coupler_screw_axes(const geom::BennettLinkage& linkage,
                                         const geom::TwoScrewCylindroid& c, double reach,
                                         int count, const Vec3& color, double radius) {
  const geom::RigidTransform from = linkage.at(linkage.reference_angle).coupler.inverse();
  std::vector<Polyline> out;
  for (int k = 0; k < count; ++k) {
    const double theta = linkage.reference_angle + 2.0 * M_PI * (k + 0.5) / count;
    const auto s = geom::FiniteScrew::from_transform(linkage.at(theta).coupler * from);
    if (s.kind != geom::ScrewKind::screw) continue;
    out.push_back(through(s.axis_line().project(c.centre()), s.axis, reach, color, radius));
  }
  return out;
}

Figure constraint_manifold_figure(const geom::BennettLinkage& linkage,
                                  const geom::TwoScrewCylindroid& c, core::TriangleMesh surface,
                                  double reach, int generators, const FigurePalette& palette) {
  Figure f = seen_from_principal_frame("perez-gracia-fig2.6", c);
  add_surface(f, std::move(surface), palette);
  f.lines = coupler_screw_axes(linkage, c, reach, generators, palette.generator, thin(reach));
  f.legend.push_back({"coupler screw axes", palette.generator});
  f.lines.push_back(nodal_segment(c, reach, palette.nodal_line));
  add_nodal_legend(f, palette);
  return f;
}

Figure two_screw_cylindroid_figure(const geom::TwoScrewCylindroid& c, core::TriangleMesh surface,
                                   double reach, const FigurePalette& palette) {
  Figure f = seen_from_principal_frame("perez-gracia-fig3.1", c);
  add_surface(f, std::move(surface), palette);
  add_screws(f, c, reach, palette, false);
  f.opacity["cylindroid"] = kSeeThrough;  // S_A and S_B run through the surface: seen through it
  f.lines.push_back(nodal_segment(c, reach, palette.nodal_line, {c.foot_a, c.foot_b}));
  add_nodal_legend(f, palette);
  return f;
}

Figure principal_axes_figure(const geom::TwoScrewCylindroid& c, core::TriangleMesh surface,
                             double reach, const FigurePalette& palette) {
  Figure f = seen_from_principal_frame("perez-gracia-fig3.2", c);
  f.view = principal_view(c, 30.0);  // a little higher: the right angle between the axes reads
  add_surface(f, std::move(surface), palette);
  add_principal_axes(f, c, 1.1 * reach, palette, bold(reach));
  f.lines.push_back(nodal_segment(c, reach, palette.nodal_line));
  add_nodal_legend(f, palette);
  return f;
}

Figure tetrahedron_figure(const geom::BennettPose& pose, const geom::TwoScrewCylindroid& c,
                          core::TriangleMesh tetrahedron, double reach, const FigurePalette& palette) {
  Figure f = seen_from_principal_frame("perez-gracia-fig4.5", c);
  if (!tetrahedron.empty()) {
    f.parts.push_back({"tetrahedron", std::move(tetrahedron), palette.tetrahedron});
    f.legend.push_back({"Bennett tetrahedron", palette.tetrahedron, Swatch::surface});
  }
  add_joint_axes(f, pose, reach, palette, true);
  add_link_lines(f, pose, reach, palette);
  for (int i = 0; i < 2; ++i)
    f.lines.push_back({{pose.feet[i], pose.feet[i + 2]}, palette.link_line, thin(reach), {}});
  return f;
}

Figure joint_axes_and_screws_figure(const geom::BennettPose& pose,
                                    const geom::TwoScrewCylindroid& c, double reach,
                                    const FigurePalette& palette) {
  Figure f = seen_from_principal_frame("perez-gracia-fig6.1", c);
  add_joint_axes(f, pose, reach, palette);
  add_screws(f, c, reach, palette);
  add_principal_axes(f, c, 0.5 * reach, palette, thin(reach));
  f.lines.push_back(through(c.centre(), c.nodal_direction(), 0.5 * reach, palette.nodal_line, thin(reach), kNodal));
  add_nodal_legend(f, palette);
  return f;
}

Figure bennett_linkage_figure(const geom::BennettPose& pose, std::vector<core::Part> links,
                              const geom::TwoScrewCylindroid& c, double reach,
                              const FigurePalette& palette) {
  Figure f = seen_from_principal_frame("perez-gracia-fig6.2", c);
  f.parts = std::move(links);
  add_link_legend(f);
  add_joint_axes(f, pose, reach, palette, true);
  add_link_lines(f, pose, reach, palette);
  return f;
}

Figure linkage_cylindroid_figure(const geom::BennettPose& pose, const geom::TwoScrewCylindroid& c,
                                 core::TriangleMesh surface, std::vector<core::Part> links,
                                 double reach, const FigurePalette& palette) {
  Figure f = seen_from_principal_frame(links.empty() ? "perez-gracia-fig6.3" : "perez-gracia-fig6.5", c);
  f.parts = std::move(links);
  add_link_legend(f);
  // With the mechanism in it (6.5) the surface is see-through: it would hide most of the links.
  if (!f.parts.empty()) f.opacity["cylindroid"] = kSeeThrough;
  add_surface(f, std::move(surface), palette);
  add_joint_axes(f, pose, reach, palette);
  add_screws(f, c, reach, palette);
  return f;
}

}  // namespace screwmesh::figures
