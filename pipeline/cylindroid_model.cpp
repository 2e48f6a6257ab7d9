// The geometry stage for the cylindroid tasks: the cylindroid's numbers, the printable solid and
// the string model of the surface, and the figures of Ramahi-Tokad Fig. 2 and Perez Gracia
// Figs. 3.1-3.2.
#include <algorithm>
#include <cmath>

#include "model_stages.h"
#include "model_scale.h"
#include "screwmesh/mesh/conoid_solid.h"
#include "screwmesh/mesh/conoid_string_model.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/ruled_surface_mesh.h"
#include "screwmesh/figures/figure_palette.h"
#include "screwmesh/figures/figure_presets.h"
#include "screwmesh/figures/perez_gracia_figures.h"
#include "screwmesh/figures/ramahi_tokad_figures.h"
#include "task_errors.h"

namespace screwmesh::pipeline {

namespace {

// Generators reach this many half nodal lengths either side of the nodal line (Ramahi-Tokad
// Fig. 2: t ∈ [−6, 6] for a half length of 2.31).
constexpr double kReach = 2.6;
const figures::FigurePalette kPalette;  // the parts' colours, as the figures show them
namespace presets = figures::presets;

// The solids of a ruled surface about its nodal line, as the options ask for them.
void add_surface_solids(const ModelOptions& options, const mesh::RuledSurface& s, const geom::Line& nodal, Model& m) {
  for (const Solid solid : options.solids) {
    if (solid == Solid::cylindroid) {
      mesh::SolidOptions o;
      o.thickness = options.thickness_mm;
      o.chordal_error = options.chordal_error_mm;
      m.parts.push_back({"cylindroid", mesh::conoid_solid(s, nodal, o), kPalette.surface});
    } else if (solid == Solid::cylindroid_strings) {
      mesh::StringModelOptions o;
      o.rod_radius = std::max(0.5 * options.thickness_mm, 0.4);
      o.chordal_error = options.chordal_error_mm;
      m.parts.push_back({"cylindroid-strings", mesh::conoid_string_model(s, nodal, o), kPalette.strings});
    } else {
      throw core::InputError("solids", "\"" + std::string(solid_name(solid)) + "\" needs a three-position task");
    }
  }
}

}  // namespace

Model line_displacement_model(const LineDisplacementTask& t, const ModelOptions& options) {
  Model m;
  const geom::FiniteScrewCylindroid unit = from_task([&] { return geom::FiniteScrewCylindroid(t.g1, t.v1, t.g2, t.v2); });
  m.report.line_displacement = unit;
  const double reach = kReach * std::max(unit.half_length(), 1e-3 * (unit.v1() - unit.v2()).norm());
  m.report.scale_mm = model_scale(options, 2.0 * reach);
  const double k = m.report.scale_mm;
  const geom::FiniteScrewCylindroid c = from_task([&] { return geom::FiniteScrewCylindroid(t.g1, k * t.v1, t.g2, k * t.v2); });
  const double tr = reach * k;
  const mesh::RuledSurface s = mesh::finite_screw_cylindroid_surface(c, -M_PI, M_PI, -tr, tr);
  add_surface_solids(options, s, c.nodal_line(), m);
  // Figure 2 of Ramahi-Tokad: π − 0.001 ≥ α ≥ −π + 0.001
  const figures::FscRanges ranges{-M_PI + 0.001, M_PI - 0.001, -tr, tr};
  const mesh::RuledSurface shown =
      mesh::finite_screw_cylindroid_surface(c, ranges.alpha0, ranges.alpha1, ranges.t0, ranges.t1);
  m.scenes[presets::ramahi_tokad_fig2] = m.scenes[presets::cylindroid] =
      figures::ramahi_tokad_figure2(c, mesh::ruled_surface_mesh(shown, options.chordal_error_mm), ranges);
  return m;
}

// The cylindroid spanned by two screws (Perez Gracia ch. 3) in its canonical form z = A sin 2θ.
Model screws_model(const ScrewsTask& t, const ModelOptions& options) {
  Model m;
  const auto c = from_task([&] { return geom::TwoScrewCylindroid::from_screws(t.screws[0], t.screws[1]); });
  m.report.screws = c;
  const double reach = kReach * std::max(c.amplitude, 1e-3 * std::max(1.0, (c.foot_a - c.foot_b).norm()));
  m.report.scale_mm = model_scale(options, 2.0 * reach);
  const geom::TwoScrewCylindroid mm = scaled_cylindroid(c, m.report.scale_mm);
  const double tr = reach * m.report.scale_mm;
  const mesh::RuledSurface s = mesh::cylindroid_surface(mm.principal_frame, mm.amplitude, -0.5 * M_PI, 0.5 * M_PI, -tr, tr);
  add_surface_solids(options, s, mesh::cylindroid_nodal_line(mm.principal_frame), m);
  const core::TriangleMesh shown = mesh::ruled_surface_mesh(s, options.chordal_error_mm);
  m.scenes[presets::perez_gracia_fig3_1] = figures::two_screw_cylindroid_figure(mm, shown, tr);
  m.scenes[presets::perez_gracia_fig3_2] = m.scenes[presets::cylindroid] = figures::principal_axes_figure(mm, shown, tr);
  return m;
}

}  // namespace screwmesh::pipeline
