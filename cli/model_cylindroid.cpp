// The geometry stage for the cylindroid tasks: the numbers of `screwmesh cylindroid`, the
// printable solid and the string model of the surface, and the figures of Ramahi-Tokad Fig. 2
// and Perez Gracia Figs. 3.1-3.2.
#include <algorithm>
#include <cmath>

#include "model.h"
#include "screwmesh/figures/figure_palette.h"
#include "screwmesh/figures/perez_gracia_figures.h"
#include "screwmesh/figures/ramahi_tokad_figures.h"
#include "screwmesh/geom/two_screw_cylindroid.h"
#include "screwmesh/mesh/conoid_solid.h"
#include "screwmesh/mesh/conoid_string_model.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/ruled_surface_mesh.h"
#include "subcommands.h"

namespace screwmesh::cli {

namespace {

// Generators reach this many half nodal lengths either side of the nodal line (Ramahi-Tokad
// Fig. 2: t ∈ [−6, 6] for a half length of 2.31).
constexpr double kReach = 2.6;
const figures::FigurePalette kPalette;  // the parts' colours, as the figures show them

// The solids of a ruled surface about its nodal line, as the spec asks for them.
void add_surface_solids(const RunSpec& spec, const mesh::RuledSurface& s, const geom::Line& nodal, Model& m) {
  for (const std::string& solid : spec.solids) {
    if (solid == "cylindroid") {
      mesh::SolidOptions o;
      o.thickness = spec.thickness_mm;
      o.chordal_error = spec.chordal_error_mm;
      m.parts.push_back({"cylindroid", mesh::conoid_solid(s, nodal, o), kPalette.surface});
    } else if (solid == "cylindroid-strings") {
      mesh::StringModelOptions o;
      o.rod_radius = std::max(0.5 * spec.thickness_mm, 0.4);
      o.chordal_error = spec.chordal_error_mm;
      m.parts.push_back({"cylindroid-strings", mesh::conoid_string_model(s, nodal, o), kPalette.strings});
    } else {
      throw core::InputError("solids", "\"" + solid + "\" needs a three-position task");
    }
  }
}

Model line_displacement_model(const RunSpec& spec) {
  Model m;
  const std::string path = "task.line_displacement";
  m.report["cylindroid"] = compute_cylindroid(json{{"line_displacement", spec.task}});
  const geom::FiniteScrewCylindroid unit = read_line_displacement(spec.task, path);
  const double reach = kReach * std::max(unit.half_length(), 1e-3 * (unit.v1() - unit.v2()).norm());
  m.scale_mm = model_scale(spec, 2.0 * reach);
  const geom::FiniteScrewCylindroid c = read_line_displacement(spec.task, path, m.scale_mm);
  const double t = reach * m.scale_mm;
  const mesh::RuledSurface s = mesh::finite_screw_cylindroid_surface(c, -M_PI, M_PI, -t, t);
  add_surface_solids(spec, s, c.nodal_line(), m);
  // Figure 2 of Ramahi-Tokad: π − 0.001 ≥ α ≥ −π + 0.001
  const figures::FscRanges ranges{-M_PI + 0.001, M_PI - 0.001, -t, t};
  const mesh::RuledSurface shown =
      mesh::finite_screw_cylindroid_surface(c, ranges.alpha0, ranges.alpha1, ranges.t0, ranges.t1);
  m.scenes["ramahi-tokad-fig2"] = m.scenes["cylindroid"] =
      figures::ramahi_tokad_figure2(c, mesh::ruled_surface_mesh(shown, spec.chordal_error_mm), ranges);
  return m;
}

// The cylindroid spanned by two screws (Perez Gracia ch. 3) in its canonical form z = A sin 2θ.
Model screws_model(const RunSpec& spec) {
  Model m;
  m.report["cylindroid"] = compute_cylindroid(json{{"screws", spec.task}});
  if (!spec.task.is_array() || spec.task.size() != 2) throw core::InputError("task.screws", "expected two screws");
  const auto c = geom::TwoScrewCylindroid::from_screws(read_screw(spec.task[0], "task.screws[0]"),
                                                       read_screw(spec.task[1], "task.screws[1]"));
  const double reach = kReach * std::max(c.amplitude, 1e-3 * std::max(1.0, (c.foot_a - c.foot_b).norm()));
  m.scale_mm = model_scale(spec, 2.0 * reach);
  const geom::TwoScrewCylindroid mm = scaled_cylindroid(c, m.scale_mm);
  const double t = reach * m.scale_mm;
  const mesh::RuledSurface s = mesh::cylindroid_surface(mm.principal_frame, mm.amplitude, -0.5 * M_PI, 0.5 * M_PI, -t, t);
  add_surface_solids(spec, s, mesh::cylindroid_nodal_line(mm.principal_frame), m);
  const core::TriangleMesh shown = mesh::ruled_surface_mesh(s, spec.chordal_error_mm);
  m.scenes["perez-gracia-fig3.1"] = figures::two_screw_cylindroid_figure(mm, shown, t);
  m.scenes["perez-gracia-fig3.2"] = m.scenes["cylindroid"] = figures::principal_axes_figure(mm, shown, t);
  return m;
}

}  // namespace

geom::TwoScrewCylindroid scaled_cylindroid(const geom::TwoScrewCylindroid& c, double k) {
  const auto scaled = [k](const geom::Screw& s) { return geom::Screw{{s.axis.direction, k * s.axis.moment}, k * s.pitch}; };
  return geom::TwoScrewCylindroid::from_screws(scaled(c.screw_a), scaled(c.screw_b));
}

Model build_cylindroid_model(const RunSpec& spec) {
  if (spec.task_kind == "line_displacement") return line_displacement_model(spec);
  return screws_model(spec);
}

}  // namespace screwmesh::cli
