// Ramahi-Tokad's Example 1 and Figure 2.
#include "screwmesh/figures/ramahi_tokad_figures.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "screwmesh/figures/cylindroid_view.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::figures {

namespace {

// The surface with its slit closed: each vertex on the generator `edge0` (the boundary at α0)
// and its nearest vertex on `edge1` (at α1), if closer than `gap`, moved to their midpoint, so
// that the two boundary generators share their positions. The paper's α range stops 0.001 short
// of ±π, which leaves a slit a ray can slip through: the silhouette pass drew it as a dotted
// line. Closed, rays meet the surface there as anywhere else (watertight: the same positions).
core::TriangleMesh closed_slit(core::TriangleMesh m, const geom::Line& edge0, const geom::Line& edge1,
                               double gap) {
  const double on = 1e-7 * gap;  // a vertex of an edge lies on its line, to rounding
  std::vector<std::uint32_t> side0, side1;
  for (std::uint32_t v = 0; v < m.vertices.size(); ++v) {
    if (edge0.distance_to(m.vertices[v]) < on) side0.push_back(v);
    else if (edge1.distance_to(m.vertices[v]) < on) side1.push_back(v);
  }
  for (const std::uint32_t a : side0) {
    std::uint32_t best = a;
    double best_d = gap;
    for (const std::uint32_t b : side1) {
      const double d = (m.vertices[b] - m.vertices[a]).norm();
      if (d < best_d) best_d = d, best = b;
    }
    if (best == a) continue;
    const Vec3 mid = 0.5 * (m.vertices[a] + m.vertices[best]);
    m.vertices[a] = m.vertices[best] = mid;
  }
  return m;
}

}  // namespace

geom::FiniteScrewCylindroid ramahi_tokad_example1() {
  return geom::FiniteScrewCylindroid(Vec3(0, 0.86602, 0.5), Vec3(8, 1.73205, 1),
                                     Vec3(0, -0.86602, 0.5), Vec3(-8, -3.4641, 2));
}

raytrace::Figure ramahi_tokad_figure2(const geom::FiniteScrewCylindroid& c, core::TriangleMesh surface,
                                      const FscRanges& ranges, int generators,
                                      const FigurePalette& palette) {
  raytrace::Figure f;
  f.name = "ramahi-tokad-fig2";
  if (!surface.empty()) {
    // The slit between α1 and α0 + 2π: as wide as the surface's two edges there lie apart.
    double slit = 0;
    // (The generator at α + π is the one at α run backwards, t → −t: across ±π the edges meet
    // point to point either way round.)
    for (int k = 0; k <= 16; ++k) {
      const double t = ranges.t0 + (ranges.t1 - ranges.t0) * k / 16, back = ranges.t0 + ranges.t1 - t;
      const Vec3 p = c.surface_point(ranges.alpha1, t);
      slit = std::max(slit, std::min((p - c.surface_point(ranges.alpha0, t)).norm(),
                                     (p - c.surface_point(ranges.alpha0, back)).norm()));
    }
    const auto generator = [&](double alpha) {
      const Vec3 a = c.surface_point(alpha, ranges.t0);
      return geom::Line::from_point_direction(a, c.surface_point(alpha, ranges.t1) - a);
    };
    const double span = std::abs(ranges.alpha1 - ranges.alpha0 - 2 * M_PI);
    if (span < 0.01 && slit > 0)
      surface = closed_slit(std::move(surface), generator(ranges.alpha0), generator(ranges.alpha1), 1.5 * slit);
    f.parts.push_back({"cylindroid-fsc", std::move(surface), palette.surface});
    f.legend.push_back({"finite screw cylindroid", palette.surface, raytrace::LegendEntry::Swatch::surface});
  }
  // Tube radii relative to the figure: thin generators, bolder axes.
  const double size = std::max(std::abs(ranges.t1 - ranges.t0), 2 * c.half_length());
  const double thin = 0.0025 * size, bold = 0.005 * size;
  for (int k = 0; k < generators; ++k) {
    const double alpha =
        ranges.alpha0 + (ranges.alpha1 - ranges.alpha0) * (k + 0.5) / std::max(generators, 1);
    f.lines.push_back({{c.surface_point(alpha, ranges.t0), c.surface_point(alpha, ranges.t1)},
                       palette.generator, thin, {}});
  }
  if (generators > 0) f.legend.push_back({"generators", palette.generator});
  // The nodal line, a little beyond the surface's ends so that it reads as a line.
  const Vec3 e0 = c.end_point(0), e1 = c.end_point(1), over = 0.15 * (e1 - e0);
  f.lines.push_back({{e0 - over, e1 + over}, palette.nodal_line, bold, "nodal line"});
  f.legend.push_back({"nodal line", palette.nodal_line});
  // Its ends Y1, Y2 (eqs. 21-22), where the surface turns back.
  f.marks.push_back({e0, "Y<sub>1</sub>", palette.nodal_line});
  f.marks.push_back({e1, "Y<sub>2</sub>", palette.nodal_line});
  const auto central = c.central_alphas();  // largest Parkin pitch first
  // The central generators, named by their Parkin pitch ℘ (eq. 33).
  f.lines.push_back({{c.surface_point(central[0], ranges.t0), c.surface_point(central[0], ranges.t1)},
                     palette.axis_max, bold, "℘<sub>max</sub>"});
  f.lines.push_back({{c.surface_point(central[1], ranges.t0), c.surface_point(central[1], ranges.t1)},
                     palette.axis_min, bold, "℘<sub>min</sub>"});
  f.legend.push_back({"central generator ℘<sub>max</sub>", palette.axis_max});
  f.legend.push_back({"central generator ℘<sub>min</sub>", palette.axis_min});
  f.view = cylindroid_view(c.nodal_line().direction, c.direction(central[0]),
                           c.direction(central[1]));
  return f;
}

}  // namespace screwmesh::figures
