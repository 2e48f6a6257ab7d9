// The geometry stage for the three-position tasks: synthesis → Bennett linkage → its cylindroid,
// tetrahedron and link parts, with the figures of Perez Gracia Figs. 4.5 and 6.1-6.5.
#include <algorithm>
#include <cmath>
#include <memory>

#include "model.h"
#include "screwmesh/figures/figure_palette.h"
#include "screwmesh/figures/perez_gracia_figures.h"
#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/mesh/bennett_link_parts.h"
#include "screwmesh/mesh/conoid_solid.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/link_collisions.h"
#include "screwmesh/mesh/ruled_surface_mesh.h"
#include "screwmesh/mesh/tetrahedron_solid.h"
#include "side_by_side.h"
#include "subcommands.h"
#include "screwmesh/core/part.h"

namespace screwmesh::cli {

namespace {

constexpr double kDeg = M_PI / 180.0;
const figures::FigurePalette kPalette;  // the parts' colours, as the figures show them

geom::Line scaled(const geom::Line& l, double k) { return {l.direction, k * l.moment}; }

// The presets that draw the links, which are then made even when no link solid is asked for.
const std::vector<std::string> kLinkFigures = {"bennett-linkage", "bennett-motion", "perez-gracia-fig6.2",
                                               "perez-gracia-fig6.4", "perez-gracia-fig6.5"};

bool figures_need_links(const RunSpec& spec) {
  return std::any_of(spec.figures.begin(), spec.figures.end(), [](const FigureSpec& f) {
    return std::count(kLinkFigures.begin(), kLinkFigures.end(), f.preset) > 0;
  });
}

std::vector<core::Part> link_parts(const std::array<core::TriangleMesh, 4>& links) {
  std::vector<core::Part> out;
  for (int i = 0; i < 4; ++i) out.push_back({"link-" + std::to_string(i + 1), links[i], kPalette.links[i]});
  return out;
}

// The coupler's cylindroid (of S12 and S13) as a surface of the model, in mm.
mesh::RuledSurface cylindroid_of(const geom::TwoScrewCylindroid& c, double scale, double reach) {
  const geom::RigidTransform frame{c.principal_frame.rotation, scale * c.principal_frame.translation};
  return mesh::cylindroid_surface(frame, scale * c.amplitude, -0.5 * M_PI, 0.5 * M_PI, -reach, reach);
}

// The collision-free input angles of the assembly (relative to the build pose), in degrees, for
// the report; `middle` gets the middle of the widest free range.
json collision_report(const mesh::BennettLinkParts& parts, const geom::BennettLinkage& linkage, double& middle) {
  const double ref = linkage.reference_angle;
  const auto sweep = mesh::collision_free_theta(
      parts, [&](double theta) { return linkage.at(ref + theta).axes; }, 36, 0.0, 2.0 * M_PI);
  json ranges = json::array();
  double widest = -1.0;
  for (const auto& r : sweep.free_ranges) {
    ranges.push_back({r[0] / kDeg, r[1] / kDeg});
    if (r[1] - r[0] > widest) { widest = r[1] - r[0]; middle = 0.5 * (r[0] + r[1]) / kDeg; }
  }
  return {{"samples", sweep.theta.size()}, {"full_turn", sweep.full_turn}, {"collision_free_ranges_deg", ranges}};
}

// Runs read, naming its errors' fields under "task." as they stand in the spec.
template <class F>
auto under_task(const RunSpec& spec, F read) {
  try {
    return read();
  } catch (const core::InputError& e) {
    throw rerooted(e, "task", spec.task_kind);
  }
}

// The figures of Perez Gracia Figs. 2.6, 3.1, 3.2, 4.5, 6.1-6.5 (and the older names of three of
// them), and the linkage's motion. `size` is the longest link (mm).
void add_figures(Model& m, const geom::RRSynthesis& syn, const geom::BennettLinkage& linkage,
                 const mesh::RuledSurface& surface, const mesh::BennettLinkParts& links,
                 const std::array<core::TriangleMesh, 4>& posed_links, const geom::BennettPose& assembled,
                 const geom::BennettPose& pose, double size, double chordal_error) {
  const double reach = 1.2 * size;
  const geom::TwoScrewCylindroid c = scaled_cylindroid(syn.cylindroid, m.scale_mm);
  const core::TriangleMesh shown = mesh::ruled_surface_mesh(surface, chordal_error);
  const std::vector<core::Part> posed = links.links[0].empty() ? std::vector<core::Part>{} : link_parts(posed_links);
  using namespace figures;
  auto& s = m.scenes;
  s["perez-gracia-fig2.6"] = constraint_manifold_figure(linkage, c, shown, reach);
  s["perez-gracia-fig3.1"] = two_screw_cylindroid_figure(c, shown, reach);
  s["perez-gracia-fig3.2"] = principal_axes_figure(c, shown, reach);
  s["perez-gracia-fig4.5"] = s["tetrahedron"] = tetrahedron_figure(pose, c, mesh::tetrahedron_solid(pose.feet), reach);
  s["perez-gracia-fig6.1"] = joint_axes_and_screws_figure(pose, c, reach);
  s["perez-gracia-fig6.2"] = s["perez-gracia-fig6.4"] = s["bennett-linkage"] =
      bennett_linkage_figure(assembled, posed, c, reach);
  s["perez-gracia-fig6.3"] = s["cylindroid"] = linkage_cylindroid_figure(pose, c, shown, {}, reach);
  s["perez-gracia-fig6.5"] = linkage_cylindroid_figure(assembled, c, shown, posed, reach);
  // The motion through the whole cycle, from the build pose; links that collide are drawn as
  // they are (docs/spec.md).
  const auto parts = std::make_shared<const mesh::BennettLinkParts>(links);
  const auto linkage_at = [linkage, parts, c, reach](double theta) {
    const geom::BennettPose p = linkage.at(linkage.reference_angle + theta);
    const bool solid = !parts->links[0].empty();
    raytrace::Figure f = bennett_linkage_figure(
        p, solid ? link_parts(mesh::posed_links(*parts, p.axes)) : std::vector<core::Part>{}, c, reach);
    f.name = "bennett-motion";
    return f;
  };
  for (const char* name : {"bennett-motion", "bennett-linkage", "perez-gracia-fig6.2", "perez-gracia-fig6.4"})
    m.motions[name] = linkage_at;
}

}  // namespace

Model build_synthesis_model(const RunSpec& spec) {
  Model m;
  const json task{{spec.task_kind, spec.task}};
  const geom::RRSynthesis syn = under_task(spec, [&] { return synthesize_task(task); });
  m.report["synthesis"] = synthesis_json(syn);
  const auto& d1 = syn.dyads[0].world, &d2 = syn.dyads[1].world;
  const geom::BennettLinkage unit = geom::BennettLinkage::from_dyads(
      d1.fixed_axis, d1.moving_axis, d2.fixed_axis, d2.moving_axis, 1e-7, "synthesis");
  m.scale_mm = model_scale(spec, 2.0 * std::max(unit.a, unit.b));
  const double k = m.scale_mm;
  const geom::BennettLinkage linkage = geom::BennettLinkage::from_dyads(
      scaled(d1.fixed_axis, k), scaled(d1.moving_axis, k), scaled(d2.fixed_axis, k),
      scaled(d2.moving_axis, k), 1e-7, "synthesis");
  const geom::BennettPose pose = linkage.at(linkage.reference_angle);
  const double reach = 1.5 * k * std::max(unit.a, unit.b);
  const mesh::RuledSurface surface = cylindroid_of(syn.cylindroid, k, reach);

  mesh::LinkPartOptions lo;
  lo.scale = 1.0;  // the axes are in mm already
  lo.clearance = spec.clearance_mm;
  lo.chordal_error = spec.chordal_error_mm;
  const bool want_links = std::count(spec.solids.begin(), spec.solids.end(), "links") ||
                          std::count(spec.solids.begin(), spec.solids.end(), "assembly") ||
                          figures_need_links(spec);
  double angle_deg = std::isnan(spec.assembly_angle_deg) ? 0.0 : spec.assembly_angle_deg;
  mesh::BennettLinkParts links;
  json sweep;
  core::TriangleMesh cylindroid_solid;
  // The links with their collision sweep, and the cylindroid's solid: independent, so side by side.
  side_by_side(
      [&] {
        if (!want_links) return;
        links = mesh::bennett_link_parts(pose.axes, lo);
        double middle = angle_deg;
        sweep = collision_report(links, linkage, middle);
        if (std::isnan(spec.assembly_angle_deg)) angle_deg = middle;
      },
      [&] {
        if (!std::count(spec.solids.begin(), spec.solids.end(), "cylindroid")) return;
        mesh::SolidOptions o;
        o.thickness = spec.thickness_mm;
        o.chordal_error = spec.chordal_error_mm;
        cylindroid_solid = mesh::conoid_solid(surface, mesh::cylindroid_nodal_line(surface.frame), o);
      });
  const geom::BennettPose assembled = linkage.at(linkage.reference_angle + angle_deg * kDeg);
  const auto posed = want_links ? mesh::posed_links(links, assembled.axes) : std::array<core::TriangleMesh, 4>{};
  const double rod = std::max(0.012 * k * std::max(unit.a, unit.b), 0.6);
  for (const std::string& solid : spec.solids) {
    if (solid == "cylindroid") {
      m.parts.push_back({"cylindroid", cylindroid_solid, kPalette.surface});
    } else if (solid == "tetrahedron") {
      m.parts.push_back({"tetrahedron", mesh::tetrahedron_solid(pose.feet), kPalette.tetrahedron});
    } else if (solid == "tetrahedron-frame") {
      m.parts.push_back({"tetrahedron-frame", mesh::tetrahedron_frame(pose.feet, rod, spec.chordal_error_mm),
                         kPalette.tetrahedron});
    } else if (solid == "links") {
      for (auto& p : link_parts(links.links)) m.parts.push_back(std::move(p));
    } else if (solid == "assembly") {
      m.assembly = link_parts(posed);
      m.report["assembly"] = sweep;
      m.report["assembly"]["input_angle_deg"] = angle_deg;  // from the build pose (position 1)
    } else {
      throw core::InputError("solids", "\"" + solid + "\" needs a cylindroid task");
    }
  }

  add_figures(m, syn, linkage, surface, links, posed, assembled, pose, k * std::max(unit.a, unit.b), spec.chordal_error_mm);
  return m;
}

}  // namespace screwmesh::cli
