// The geometry stage for the three-position tasks: synthesis → Bennett linkage → its cylindroid,
// tetrahedron and link parts, with the figures of Perez Gracia Figs. 2.6, 3.1, 3.2, 4.5, 6.1-6.5.
#include <algorithm>
#include <cmath>
#include <memory>

#include "screwmesh/core/angle_units.h"
#include "model_scale.h"
#include "kit_model.h"
#include "mjcf_model.h"
#include "model_stages.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/core/short_number.h"
#include "screwmesh/geom/link_design_search.h"
#include "screwmesh/mesh/bennett_link_parts.h"
#include "screwmesh/pipeline/job.h"
#include "screwmesh/mesh/conoid_solid.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/link_collisions.h"
#include "screwmesh/mesh/ruled_surface_mesh.h"
#include "screwmesh/mesh/tetrahedron_solid.h"
#include "screwmesh/figures/figure_palette.h"
#include "screwmesh/figures/figure_presets.h"
#include "screwmesh/figures/perez_gracia_figures.h"
#include "screwmesh/pipeline/side_by_side.h"
#include "step_parts.h"
#include "screwmesh/geom/link_solid.h"

namespace screwmesh::pipeline {

namespace {

const figures::FigurePalette kPalette;  // the parts' colours, as the figures show them

geom::Line scaled(const geom::Line& l, double k) { return {l.direction, k * l.moment}; }

bool wants(const ModelOptions& o, Solid solid) { return has_solid(o.solids, solid); }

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

// The design in words, for report.json: offsets and sides per joint, the bars' routes.
std::string design_words(const geom::LinkDesign& d) {
  std::string out;
  for (int k = 0; k < 4; ++k) {
    const auto& r = d.route[k];
    out += (k ? "; " : "") + std::string("joint ") + std::to_string(k + 1) + ": offset " +
           core::short_number(d.offset[k]) + " mm, side " + (d.pin_side[k] > 0 ? "+" : "-") + "; link " +
           std::to_string(k + 1) + ": " +
           (r.reach > 0 ? "cranked, reach " + core::short_number(r.reach) + " mm, turns " +
                              core::short_number(r.turn_start / core::kRadiansPerDegree) + "/" + core::short_number(r.turn_end / core::kRadiansPerDegree) +
                              " deg, lifts " + core::short_number(r.lift_start) + "/" + core::short_number(r.lift_end) + " mm"
                        : std::string("straight"));
  }
  return out;
}

// The certified free input angles of the design (relative to the build pose), in degrees;
// input_angle_deg gets the middle of the widest free range.
AssemblyReport clearance_report(const geom::LinkDesignResult& found) {
  const geom::LinkClearance& c = found.clearance;
  AssemblyReport r;
  r.full_turn = c.full_turn;
  double widest = -1.0;
  for (const auto& f : c.free_ranges) {
    r.collision_free_ranges_deg.push_back({f[0] / core::kRadiansPerDegree, f[1] / core::kRadiansPerDegree});
    if (f[1] - f[0] > widest) { widest = f[1] - f[0]; r.input_angle_deg = 0.5 * (f[0] + f[1]) / core::kRadiansPerDegree; }
  }
  if (c.full_turn) r.input_angle_deg = 0.0;
  if (std::isfinite(c.least.gap)) {
    r.min_clearance_mm = c.least.gap;
    r.min_clearance_at_deg = c.least.theta / core::kRadiansPerDegree;
    r.min_clearance_links = {c.least.links[0] + 1, c.least.links[1] + 1};
  }
  r.joint_clearance_mm = found.layout.sizes.clearance;
  r.axial_clearance_mm = found.layout.sizes.axial_clearance;
  r.distance_queries = c.distance_queries;
  r.designs_tried = found.designs_tried;
  r.design = design_words(found.design);
  r.why_not_full_turn = found.reason;
  return r;
}

// The links' sizes, a refusal naming the spec's option: the clearances by their names, the
// sizes of bosses, pins and bars (made from the links' lengths) by the model's scale.
geom::LinkSizes sized_links(const std::array<geom::Line, 4>& axes, const geom::LinkSizeOptions& so) {
  try {
    return geom::size_links(geom::link_lengths(axes), so);
  } catch (const core::InputError& e) {
    if (e.field_path == "clearance") throw core::InputError("clearance_mm", e.reason);
    if (e.field_path == "axial_clearance") throw core::InputError("axial_clearance_mm", e.reason);
    if (e.field_path.rfind("joint_axes", 0) == 0) throw core::InputError("task", e.reason);
    throw core::InputError("scale_mm", "links too small to print: " + e.field_path + ": " + e.reason);
  }
}

// The links that collide at input angle θ (radians from the build pose) as a message.
std::string colliding_at(const mesh::BennettLinkParts& links, const geom::BennettLinkage& linkage, double theta) {
  const auto hits = mesh::colliding_links(mesh::posed_links(links, linkage.at(linkage.reference_angle + theta).axes));
  std::string out;
  for (const auto& h : hits) out += (out.empty() ? "" : ", ") + ("link-" + std::to_string(h[0] + 1)) + " and link-" + std::to_string(h[1] + 1);
  return out;
}

// The linkage, in millimetres, and what it was built from.
struct Linkage {
  geom::BennettLinkage linkage;
  double size = 0.0;   // the longest link, mm
  double scale = 1.0;  // mm per input unit
};

// The Bennett linkage of the synthesis' two dyads with every length times k. That the dyads form
// none is the task's doing, so the refusal names "task".
geom::BennettLinkage linkage_of(const geom::RRSynthesis& syn, double k) {
  const auto& d1 = syn.dyads[0].world, &d2 = syn.dyads[1].world;
  try {
    return geom::BennettLinkage::from_dyads(scaled(d1.fixed_axis, k), scaled(d1.moving_axis, k),
                                            scaled(d2.fixed_axis, k), scaled(d2.moving_axis, k), 1e-7);
  } catch (const core::InputError& e) {
    throw core::InputError("task", e.reason);
  }
}

// The Bennett linkage of the two dyads, scaled to the model (mm). k × moment is exact at k = 1,
// so the unit linkage is the input's own.
Linkage scaled_linkage(const geom::RRSynthesis& syn, const ModelOptions& options) {
  const geom::BennettLinkage unit = linkage_of(syn, 1.0);
  const double k = model_scale(options, 2.0 * std::max(unit.a, unit.b));
  return {linkage_of(syn, k), k * std::max(unit.a, unit.b), k};
}

// The figures of Perez Gracia Figs. 2.6, 3.1, 3.2, 4.5, 6.1-6.5 (and the older names of three of
// them), and the linkage's motion. `size` is the longest link (mm).
void add_figures(Model& m, const geom::RRSynthesis& syn, const Linkage& l, const mesh::RuledSurface& surface,
                 const mesh::BennettLinkParts& links, const std::array<core::TriangleMesh, 4>& posed_links,
                 const geom::BennettPose& assembled, double chordal_error) {
  const double reach = 1.2 * l.size;
  const geom::BennettLinkage& linkage = l.linkage;
  const geom::BennettPose pose = linkage.at(linkage.reference_angle);
  const geom::TwoScrewCylindroid c = scaled_cylindroid(syn.cylindroid, l.scale);
  const core::TriangleMesh shown = mesh::ruled_surface_mesh(surface, chordal_error);
  const std::vector<core::Part> posed = links.links[0].empty() ? std::vector<core::Part>{} : link_parts(posed_links);
  using namespace figures;
  auto& s = m.scenes;
  s[presets::perez_gracia_fig2_6] = constraint_manifold_figure(linkage, c, shown, reach);
  s[presets::perez_gracia_fig3_1] = two_screw_cylindroid_figure(c, shown, reach);
  s[presets::perez_gracia_fig3_2] = principal_axes_figure(c, shown, reach);
  s[presets::perez_gracia_fig4_5] = s[presets::tetrahedron] =
      tetrahedron_figure(pose, c, mesh::tetrahedron_solid(pose.feet), reach);
  s[presets::perez_gracia_fig6_1] = joint_axes_and_screws_figure(pose, c, reach);
  s[presets::perez_gracia_fig6_2] = s[presets::perez_gracia_fig6_4] = s[presets::bennett_linkage] =
      bennett_linkage_figure(assembled, posed, c, reach);
  s[presets::perez_gracia_fig6_3] = s[presets::cylindroid] = linkage_cylindroid_figure(pose, c, shown, {}, reach);
  s[presets::perez_gracia_fig6_5] = linkage_cylindroid_figure(assembled, c, shown, posed, reach);
  // The motion through the whole cycle, from the build pose; links that collide are drawn as
  // they are (docs/spec.md).
  const auto parts = std::make_shared<const mesh::BennettLinkParts>(links);
  const auto linkage_at = [linkage, parts, c, reach](double theta) {
    const geom::BennettPose p = linkage.at(linkage.reference_angle + theta);
    const bool solid = !parts->links[0].empty();
    raytrace::Figure f = bennett_linkage_figure(
        p, solid ? link_parts(mesh::posed_links(*parts, p.axes)) : std::vector<core::Part>{}, c, reach);
    f.name = presets::bennett_motion;
    return f;
  };
  // Every preset of a linkage that moves moves through this one cycle.
  for (const FigurePreset& preset : figure_presets())
    if (preset.moves && preset.of(PresetSource::bennett_linkage)) m.motions[preset.name] = linkage_at;
}

// The keys of motion.glb: one a degree over a full turn, or over the widest free range (none when
// the links collide everywhere).
std::optional<LinkageMotion> linkage_motion(const mesh::BennettLinkParts& links, const geom::BennettLinkage& linkage,
                                            const AssemblyReport& sweep) {
  std::array<double, 2> range{0.0, 360.0};
  if (!sweep.full_turn) {
    if (sweep.collision_free_ranges_deg.empty()) return std::nullopt;
    range = sweep.collision_free_ranges_deg.front();
    for (const auto& r : sweep.collision_free_ranges_deg)
      if (r[1] - r[0] > range[1] - range[0]) range = r;
  }
  LinkageMotion motion;
  motion.full_turn = sweep.full_turn;
  const auto parts = link_parts(links.links);
  std::copy(parts.begin(), parts.end(), motion.links.begin());
  for (int i = 0; i < 4; ++i) motion.exact[i] = geom::link_solid(links.layout, i);  // the print's STEP
  const int steps = std::max(1, int(std::ceil(range[1] - range[0] - 1e-9)));
  for (int k = 0; k <= steps; ++k) {
    const double deg = range[0] + (range[1] - range[0]) * k / steps;
    const auto axes = linkage.at(linkage.reference_angle + deg * core::kRadiansPerDegree).axes;
    std::array<geom::RigidTransform, 4> pose;
    for (int i = 0; i < 4; ++i) pose[i] = mesh::link_motion(links, i, axes);
    motion.theta_deg.push_back(deg);
    motion.poses.push_back(pose);
  }
  return motion;
}

// The solids the options name, in their order.
void add_solids(Model& m, const ModelOptions& options, const geom::BennettPose& pose, double size,
                const core::TriangleMesh& cylindroid_solid, const mesh::BennettLinkParts& links,
                const std::array<core::TriangleMesh, 4>& posed) {
  const double rod = std::max(0.012 * size, 0.6);
  for (const Solid solid : options.solids) {
    if (solid == Solid::cylindroid) {
      m.parts.push_back({"cylindroid", cylindroid_solid, kPalette.surface});
    } else if (solid == Solid::tetrahedron) {
      m.parts.push_back({"tetrahedron", mesh::tetrahedron_solid(pose.feet), kPalette.tetrahedron});
      m.exact["tetrahedron"] = {{"tetrahedron", exact_polyhedron(m.parts.back().mesh)}};
    } else if (solid == Solid::tetrahedron_frame) {
      m.parts.push_back({"tetrahedron-frame", mesh::tetrahedron_frame(pose.feet, rod, options.chordal_error_mm),
                         kPalette.tetrahedron});
    } else if (solid == Solid::links) {
      for (auto& p : link_parts(links.links)) m.parts.push_back(std::move(p));
    } else if (solid == Solid::assembly) {
      m.assembly = link_parts(posed);
    } else if (solid == Solid::kit || solid == Solid::mjcf) {
      // made beside the links' design (kit_model), and from the links (mjcf_model)
    } else {
      throw core::InputError("solids", "\"" + std::string(solid_name(solid)) + "\" needs a cylindroid task");
    }
  }
}

}  // namespace

Model synthesis_model(const geom::RRSynthesis& syn, const ModelOptions& options) {
  Model m;
  m.report.synthesis = syn;
  const Linkage l = scaled_linkage(syn, options);
  m.report.scale_mm = l.scale;
  const geom::BennettPose pose = l.linkage.at(l.linkage.reference_angle);
  const mesh::RuledSurface surface = cylindroid_of(syn.cylindroid, l.scale, 1.5 * l.size);

  const bool want_links = wants(options, Solid::links) || wants(options, Solid::assembly) || options.links_shown ||
                          wants(options, Solid::print) || wants(options, Solid::kit) || wants(options, Solid::mjcf);
  mesh::BennettLinkParts links;
  AssemblyReport sweep;
  core::TriangleMesh cylindroid_solid;
  // The link design, certified, and its parts; and the cylindroid's solid: independent, so side
  // by side.
  side_by_side(
      [&] {
        if (!want_links) return;
        geom::LinkSizeOptions so;
        so.clearance = options.clearance_mm;
        so.axial_clearance = options.axial_clearance_mm;
        const geom::LinkSizes sizes = sized_links(pose.axes, so);
        geom::LinkDesignSearchOptions search;
        search.clearance.gap = options.clearance_mm;
        const geom::LinkDesignResult found = geom::search_link_design(l.linkage, sizes, search);
        links = mesh::bennett_link_parts(found.layout, options.chordal_error_mm);
        sweep = clearance_report(found);
        if (wants(options, Solid::kit)) {
          KitModel kit = kit_model(l.linkage, sizes, found.design, options);
          m.report.kit = std::move(kit.report);
          m.placed = std::move(kit.parts);
          for (const cad::StepSolid& s : kit.exact) m.exact[s.name] = {s};
        }
      },
      [&] {
        if (!wants(options, Solid::cylindroid)) return;
        mesh::SolidOptions o;
        o.thickness = options.thickness_mm;
        o.chordal_error = options.chordal_error_mm;
        cylindroid_solid = mesh::conoid_solid(surface, mesh::cylindroid_nodal_line(surface.frame), o);
      });
  const double angle_deg = std::isnan(options.assembly_angle_deg) ? (want_links ? sweep.input_angle_deg : 0.0)
                                                                  : options.assembly_angle_deg;
  // Never an assembly or print whose links interpenetrate: at the chosen angle the certificate
  // must hold (or, at an angle it leaves out, the meshes must at least clear).
  if (wants(options, Solid::assembly) || wants(options, Solid::print)) {
    if (sweep.collision_free_ranges_deg.empty())
      throw core::InvalidMeshError("assembly: no design of the links turns free of collisions (" + sweep.why_not_full_turn + ")");
    bool inside = sweep.full_turn;
    for (const auto& r : sweep.collision_free_ranges_deg)
      for (const double turn : {-360.0, 0.0, 360.0}) inside |= angle_deg + turn >= r[0] && angle_deg + turn <= r[1];
    if (!inside) {
      const std::string hits = colliding_at(links, l.linkage, angle_deg * core::kRadiansPerDegree);
      if (!hits.empty())
        throw core::InvalidMeshError("assembly_angle_deg: at " + core::short_number(angle_deg) + " deg " + hits + " interpenetrate");
    }
  }
  const geom::BennettPose assembled = l.linkage.at(l.linkage.reference_angle + angle_deg * core::kRadiansPerDegree);
  const auto posed = want_links ? mesh::posed_links(links, assembled.axes) : std::array<core::TriangleMesh, 4>{};
  add_solids(m, options, pose, l.size, cylindroid_solid, links, posed);
  if (want_links) add_exact_links(m, links, assembled.axes);  // format step's solids, beside the meshes
  if (wants(options, Solid::assembly)) {
    sweep.input_angle_deg = angle_deg;  // from the build pose (position 1)
    m.report.assembly = sweep;
  }
  if (want_links) m.motion = linkage_motion(links, l.linkage, sweep);
  if (wants(options, Solid::mjcf)) m.mjcf = mjcf_linkage(links, options);
  add_figures(m, syn, l, surface, links, posed, assembled, options.chordal_error_mm);
  return m;
}

}  // namespace screwmesh::pipeline
