#include "screwmesh/report/report_json.h"

#include <cmath>

#include "screwmesh/spec/check_json.h"
#include "screwmesh/spec/cylindroid_json.h"
#include "screwmesh/spec/json_units.h"
#include "screwmesh/spec/synthesis_json.h"

namespace screwmesh::report {

using spec::finite_screw_cylindroid_json;
using spec::part_print_json;
using spec::synthesis_json;
using spec::two_screw_cylindroid_json;

namespace {

// report.json "print": the printability analysis of the print-in-place layout, per link, and
// whether the print was written or why not.
json print_json(const pipeline::PrintReport& p) {
  json links = json::array();
  for (std::size_t i = 0; i < p.analysis.parts.size(); ++i) {
    json l = part_print_json(p.analysis.parts[i]);
    l["link"] = i + 1;
    links.push_back(l);
  }
  json out = {{"verdict", std::string(mesh::verdict_name(p.analysis.verdict))},
              {"links", links},
              {"min_gap_mm", std::isfinite(p.analysis.min_gap_mm) ? json(p.analysis.min_gap_mm) : json(nullptr)},
              {"written", p.refusal.empty()}};
  if (!p.refusal.empty()) out["refusal"] = p.refusal;
  return out;
}

// report.json "kit": the hardware and its bill of materials, the certificate with the hardware,
// and each link's printability alone.
json kit_json(const pipeline::KitReport& k) {
  json bill = json::array(), ranges = json::array(), parts = json::array();
  for (const auto& b : k.bill_of_materials)
    bill.push_back({{"item", b.item}, {"size", b.size}, {"length_mm", b.length_mm}, {"count", b.count}});
  for (const auto& f : k.collision_free_ranges_deg) ranges.push_back({f[0], f[1]});
  for (std::size_t i = 0; i < k.parts.size(); ++i) {
    json p = part_print_json(k.parts[i].parts.at(0));
    p["part"] = "kit-link-" + std::to_string(i + 1);
    p["verdict"] = std::string(mesh::verdict_name(k.parts[i].verdict));
    parts.push_back(p);
  }
  json out = {{"screw", k.screw},
              {"bill_of_materials", bill},
              {"hole_diameter_mm", k.hole_diameter_mm},
              {"washer_gap_mm", k.washer_gap_mm},
              {"full_turn", k.full_turn},
              {"certified", true},
              {"collision_free_ranges_deg", ranges},
              {"min_clearance_mm", std::isfinite(k.min_clearance_mm) ? json(k.min_clearance_mm) : json(nullptr)},
              {"designs_tried", k.designs_tried},
              {"parts", parts},
              {"written", k.refusal.empty()}};
  if (!k.refusal.empty()) out["refusal"] = k.refusal;
  if (!k.support_needed.empty()) out["support_needed"] = k.support_needed;
  return out;
}

}  // namespace

json report_json(const pipeline::Report& r) {
  json out;
  if (r.line_displacement) out["cylindroid"] = finite_screw_cylindroid_json(*r.line_displacement);
  if (r.screws) out["cylindroid"] = two_screw_cylindroid_json(*r.screws);
  if (r.synthesis) out["synthesis"] = synthesis_json(*r.synthesis);
  if (r.assembly) {
    json ranges = json::array();
    for (const auto& f : r.assembly->collision_free_ranges_deg) ranges.push_back({f[0], f[1]});
    const pipeline::AssemblyReport& a = *r.assembly;
    out["assembly"] = {{"full_turn", a.full_turn},
                       {"certified", true},  // always: the ranges come from intervals of θ, not samples (geom::link_clearance)
                       {"collision_free_ranges_deg", ranges},
                       {"input_angle_deg", a.input_angle_deg},
                       {"min_clearance_mm", a.min_clearance_mm},
                       {"min_clearance_at", {{"input_angle_deg", a.min_clearance_at_deg},
                                             {"links", {a.min_clearance_links[0], a.min_clearance_links[1]}}}},
                       {"joint_clearance_mm", {{"radial", a.joint_clearance_mm}, {"axial", a.axial_clearance_mm}}},
                       {"design", a.design},
                       {"certificate", {{"distance_queries", a.distance_queries}, {"designs_tried", a.designs_tried}}}};
    if (!a.full_turn) out["assembly"]["why_not_full_turn"] = a.why_not_full_turn;
  }
  if (r.print) out["print"] = print_json(*r.print);
  if (r.kit) out["kit"] = kit_json(*r.kit);
  out["task_kind"] = r.task_kind;
  out["scale_mm"] = r.scale_mm;
  if (!r.description.empty()) out["description"] = r.description;
  return out;
}

json report_units(const pipeline::Report& r) {
  json units = json::object();
  if (r.line_displacement) units["cylindroid"] = spec::finite_screw_cylindroid_units();
  if (r.screws) units["cylindroid"] = spec::two_screw_cylindroid_units();
  if (r.synthesis) units["synthesis"] = spec::synthesis_units();
  return units;
}

}  // namespace screwmesh::report
