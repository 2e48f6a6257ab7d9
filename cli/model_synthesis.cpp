// The geometry stage for the three-position tasks: synthesis → Bennett linkage → its cylindroid,
// tetrahedron and link parts, with the figures of Perez Gracia Figs. 4.5 and 6.1-6.5.
#include <algorithm>
#include <cmath>

#include "model.h"
#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/mesh/bennett_link_parts.h"
#include "screwmesh/mesh/conoid_solid.h"
#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/link_collisions.h"
#include "screwmesh/mesh/ruled_surface_mesh.h"
#include "screwmesh/mesh/tetrahedron_solid.h"
#include "subcommands.h"

namespace screwmesh::cli {

namespace {

constexpr double kDeg = M_PI / 180.0;
const geom::Vec3 kSurfaceColor(0.80, 0.56, 0.28), kTetraColor(0.55, 0.70, 0.45);
const std::array<geom::Vec3, 4> kLinkColors = {geom::Vec3(0.75, 0.20, 0.15), geom::Vec3(0.20, 0.45, 0.75),
                                               geom::Vec3(0.85, 0.65, 0.20), geom::Vec3(0.35, 0.35, 0.38)};

geom::Line scaled(const geom::Line& l, double k) { return {l.direction, k * l.moment}; }

// The joint axes drawn as long thin lines through their feet.
std::vector<raytrace::Polyline> axis_lines(const geom::BennettPose& pose, double half_length) {
  std::vector<raytrace::Polyline> out;
  for (int i = 0; i < 4; ++i) {
    const geom::Vec3 c = pose.feet[i], d = pose.axes[i].direction;
    out.push_back({{c - half_length * d, c + half_length * d}, geom::Vec3(0.1, 0.1, 0.1), 0.0});
  }
  return out;
}

std::vector<geom::Part> link_parts(const std::array<geom::TriangleMesh, 4>& links) {
  std::vector<geom::Part> out;
  for (int i = 0; i < 4; ++i) out.push_back({"link-" + std::to_string(i + 1), links[i], kLinkColors[i]});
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
  } catch (const geom::InputError& e) {
    const std::string why = std::string(e.what()).substr(e.field_path.empty() ? 0 : e.field_path.size() + 2);
    throw geom::InputError("task." + (e.field_path.empty() ? spec.task_kind : e.field_path), why);
  }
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
                          std::count(spec.solids.begin(), spec.solids.end(), "assembly");
  const mesh::BennettLinkParts links = want_links ? mesh::bennett_link_parts(pose.axes, lo) : mesh::BennettLinkParts{};
  double angle_deg = std::isnan(spec.assembly_angle_deg) ? 0.0 : spec.assembly_angle_deg;
  json sweep;
  if (want_links) {
    double middle = angle_deg;
    sweep = collision_report(links, linkage, middle);
    if (std::isnan(spec.assembly_angle_deg)) angle_deg = middle;
  }
  const geom::BennettPose assembled = linkage.at(linkage.reference_angle + angle_deg * kDeg);
  const auto posed = want_links ? mesh::posed_links(links, assembled.axes) : std::array<geom::TriangleMesh, 4>{};
  const double rod = std::max(0.012 * k * std::max(unit.a, unit.b), 0.6);
  for (const std::string& solid : spec.solids) {
    if (solid == "cylindroid") {
      mesh::SolidOptions o;
      o.thickness = spec.thickness_mm;
      o.chordal_error = spec.chordal_error_mm;
      m.parts.push_back({"cylindroid", mesh::conoid_solid(surface, mesh::cylindroid_nodal_line(surface.frame), o),
                         kSurfaceColor});
    } else if (solid == "tetrahedron") {
      m.parts.push_back({"tetrahedron", mesh::tetrahedron_solid(pose.feet), kTetraColor});
    } else if (solid == "tetrahedron-frame") {
      m.parts.push_back({"tetrahedron-frame", mesh::tetrahedron_frame(pose.feet, rod, spec.chordal_error_mm),
                         kTetraColor});
    } else if (solid == "links") {
      for (auto& p : link_parts(links.links)) m.parts.push_back(std::move(p));
    } else if (solid == "assembly") {
      m.assembly = link_parts(posed);
      m.report["assembly"] = sweep;
      m.report["assembly"]["input_angle_deg"] = angle_deg;  // from the build pose (position 1)
    } else {
      throw geom::InputError("solids", "\"" + solid + "\" needs a cylindroid task");
    }
  }

  // Figures: the linkage (Perez Gracia Figs. 6.1, 6.2, 6.4), with its cylindroid (6.3, 6.5), and
  // the tetrahedron (4.5).
  const double line_half = 1.2 * k * std::max(unit.a, unit.b);
  raytrace::Figure linkage_fig;
  linkage_fig.parts = want_links ? link_parts(posed) : std::vector<geom::Part>{};
  linkage_fig.lines = axis_lines(assembled, line_half);
  m.scenes["bennett-linkage"] = linkage_fig;
  raytrace::Figure cyl_fig;
  cyl_fig.parts = {{"cylindroid", mesh::ruled_surface_mesh(surface, spec.chordal_error_mm), kSurfaceColor}};
  cyl_fig.lines = axis_lines(pose, line_half);
  m.scenes["cylindroid"] = cyl_fig;
  raytrace::Figure tet_fig;
  tet_fig.parts = {{"tetrahedron", mesh::tetrahedron_solid(pose.feet), kTetraColor}};
  tet_fig.lines = axis_lines(pose, line_half);
  m.scenes["tetrahedron"] = tet_fig;
  return m;
}

}  // namespace screwmesh::cli
