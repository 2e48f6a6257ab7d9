// Ramahi-Tokad's Example 1 and Figure 2.
#include "screwmesh/figures/ramahi_tokad_figures.h"

#include <algorithm>

#include "screwmesh/figures/cylindroid_view.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::figures {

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
  f.legend.push_back({"central generator, largest ℘", palette.axis_max});
  f.legend.push_back({"central generator, smallest ℘", palette.axis_min});
  f.view = cylindroid_view(c.nodal_line().direction, c.direction(central[0]),
                           c.direction(central[1]));
  return f;
}

}  // namespace screwmesh::figures
