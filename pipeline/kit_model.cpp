// The bolted kit: the links with plain holes and their hardware, certified over the cycle, each
// link turned to print alone with no support (kit_model.h).
#include "kit_model.h"

#include <algorithm>
#include <cmath>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"
#include "screwmesh/figures/figure_palette.h"
#include "screwmesh/geom/keel.h"
#include "screwmesh/geom/kit_link_solid.h"
#include "screwmesh/geom/link_design_search.h"
#include "screwmesh/mesh/kit_link_parts.h"
#include "screwmesh/mesh/print_analysis.h"
#include "screwmesh/mesh/transform_mesh.h"

namespace screwmesh::pipeline {
namespace {

constexpr double kLeastContact = 10.0;  // mm²: a first layer smaller than that comes loose
const figures::FigurePalette kPalette;

// Link i prints with its common normal upright: both its joint axes lie level, so its keels and
// teardrop holes face down at most 44.5°; its boss (joint i) on the bed, or (flipped[i]) its ring.
std::array<geom::Vec3, 4> print_downs(const geom::LinkLayout& l, const std::array<bool, 4>& flipped) {
  std::array<geom::Vec3, 4> down;
  for (int i = 0; i < 4; ++i) down[i] = (flipped[i] ? -1.0 : 1.0) * (l.foot[i] - l.foot[(i + 1) % 4]).normalized();
  return down;
}

// Where link i stands: its boss (end 0) or ring (end 1), whichever lies lower, cut flat at the
// depth (mm below its axis, along down) of the lowest point of the link's other pieces, so that
// the flat is the link's lowest face. The depth is 0 when that leaves less than kLeastContact.
struct Stand {
  int end = 0;
  double depth = 0.0;
};
Stand stand_of(const geom::LinkLayout& l, int i) {
  const geom::Vec3& down = l.design.down[i];
  const geom::LinkPiece* low = nullptr;
  for (const geom::LinkPiece& p : l.links[i])
    if ((p.kind == geom::LinkPieceKind::boss || p.kind == geom::LinkPieceKind::ring) &&
        (!low || p.part.centre().dot(down) > low->part.centre().dot(down)))
      low = &p;
  const double axis = low->part.centre().dot(down);
  double depth = 1.05 * l.sizes.boss_radius;
  for (const geom::LinkPiece& p : l.links[i])
    if (&p != low && p.kind != geom::LinkPieceKind::hardware)
      depth = std::max(depth, p.part.support(down).dot(down) + p.part.margin() - axis);
  const double contact = 2.0 * geom::flat_keel_half_width(l.sizes.boss_radius, depth) * l.sizes.boss_width;
  return {low->kind == geom::LinkPieceKind::boss ? 0 : 1, contact >= kLeastContact ? depth : 0.0};
}

// Link i turned to print: down to −Z, its boss' axis along +X.
geom::RigidTransform print_turn(const geom::LinkLayout& l, int i) {
  const geom::Vec3 z = -l.design.down[i], x = l.axes[i].direction;
  geom::Mat3 rows;
  rows.row(0) = x.transpose();
  rows.row(1) = z.cross(x).transpose();
  rows.row(2) = z.transpose();
  return {rows, geom::Vec3::Zero()};
}

// The hardware of four joints: one screw, nut and three washers a joint.
std::vector<KitBillLine> bill_of_materials(const geom::KitHardware& h, double grip) {
  return {{"socket head cap screw ISO 4762", h.size, geom::screw_length(h, grip), 4},
          {"plain washer ISO 7089", h.size, h.washer_thickness, 12},
          {"nylon-insert lock nut ISO 10511", h.size, h.nut_height, 4}};
}

// The certified design of the bolted links: the print-in-place design when it turns fully with
// the hardware, else the design search's.
geom::LinkDesignResult certified(const geom::BennettLinkage& linkage, const geom::LinkSizes& sizes,
                                 geom::LinkDesign design, const std::array<bool, 4>& flipped, double gap) {
  const std::array<geom::Line, 4> axes = linkage.at(linkage.reference_angle).axes;
  geom::LinkClearanceOptions c;
  c.gap = gap;
  try {
    design.flat_depth = {};
    design.down = {};
    design.down = print_downs(geom::link_layout(axes, sizes, design), flipped);
    geom::LinkLayout layout = geom::link_layout(axes, sizes, design);
    geom::LinkClearance clearance = geom::link_clearance(linkage, layout, c);
    if (clearance.full_turn && geom::bars_rise(layout) && geom::keels_fed(layout)) return {design, std::move(layout), std::move(clearance), 0, ""};
  } catch (const core::InputError&) {
    // the hardware does not fit this design's bars: search
  }
  geom::LinkDesignSearchOptions o;
  o.clearance = c;
  o.down = design.down;
  return geom::search_link_design(linkage, sizes, o);
}

// One try: certify the bolted links with keels toward the given sides, stand each on its lower
// end, mesh, turn and analyse each alone.
KitModel attempt(const geom::BennettLinkage& linkage, const geom::LinkSizes& bolted, const geom::LinkDesign& design,
                 const std::array<bool, 4>& flipped, const ModelOptions& options, const geom::KitHardware& h) {
  KitModel m;
  KitReport& r = m.report;
  r.screw = h.size;
  r.hole_diameter_mm = h.hole_diameter;
  r.washer_gap_mm = h.washer_thickness;
  r.bill_of_materials = bill_of_materials(h, 2.0 * bolted.boss_width);
  geom::LinkDesignResult found = certified(linkage, bolted, design, flipped, options.clearance_mm);
  r.full_turn = found.clearance.full_turn;
  for (const auto& f : found.clearance.free_ranges) r.collision_free_ranges_deg.push_back({f[0] * core::kDegreesPerRadian, f[1] * core::kDegreesPerRadian});
  r.min_clearance_mm = found.clearance.least.gap;
  r.designs_tried = found.designs_tried;
  if (!r.full_turn) {
    r.refusal = "with " + h.size + " hardware no design of the links turns fully (" + found.reason + ")";
    return m;
  }
  // Each link cut flat where it stands: a subset of the certified pieces, so the certificate holds.
  for (int i = 0; i < 4; ++i) {
    const Stand st = stand_of(found.layout, i);
    if (st.depth == 0.0) {
      r.refusal = "link " + std::to_string(i + 1) + " reaches too far below its lower end to stand on it";
      return m;
    }
    found.design.flat_depth[i][std::size_t(st.end)] = st.depth;
  }
  const geom::LinkLayout layout = geom::link_layout(found.layout.axes, bolted, found.design);
  const auto links = mesh::kit_link_parts(layout, options.chordal_error_mm);
  std::string why;
  for (int i = 0; i < 4; ++i) {
    const std::string name = "kit-link-" + std::to_string(i + 1);
    core::Part p{name, mesh::transform_mesh(links[i], print_turn(layout, i)), kPalette.links[i]};
    m.exact.push_back({name, geom::kit_link_solid(layout, i), print_turn(layout, i)});
    r.parts.push_back(mesh::analyze_print(p.mesh));
    if (r.parts.back().verdict != mesh::PrintVerdict::free)
      why += (why.empty() ? "" : ", ") + p.name + " (" + std::string(mesh::verdict_name(r.parts.back().verdict)) + ")";
    m.parts.push_back(std::move(p));
  }
  if (why.empty()) return m;
  if (options.kit_allow_support) {
    r.support_needed = why;
  } else {
    r.refusal = "not every link prints alone without support: " + why;
    m.parts.clear();
    m.exact.clear();
  }
  return m;
}

}  // namespace

KitModel kit_model(const geom::BennettLinkage& linkage, const geom::LinkSizes& sizes, const geom::LinkDesign& design,
                   const ModelOptions& options) {
  const geom::KitHardware h = geom::kit_hardware(options.kit_screw);
  const geom::LinkSizes bolted = geom::bolted_sizes(sizes, h);
  KitModel m;
  // Each link first on its boss; a link that does not print free alone is turned over, onto its
  // ring, and the design certified again with its keels the other way.
  std::array<bool, 4> flipped{};
  m = attempt(linkage, bolted, design, flipped, options, h);
  if (!m.report.full_turn) return m;
  bool again = false;
  for (std::size_t i = 0; i < m.report.parts.size(); ++i)
    if (m.report.parts[i].verdict != mesh::PrintVerdict::free) flipped[i] = true, again = true;
  if (!again) return m;
  // Turned over, the design must be certified anew; where that fails, the first try's answer
  // (which links need support) is the one to give.
  KitModel turned = attempt(linkage, bolted, design, flipped, options, h);
  return turned.report.full_turn && turned.report.refusal.empty() && turned.report.support_needed.empty() ? turned : m;
}

}  // namespace screwmesh::pipeline
