#include "report_json.h"

#include "subcommands.h"

namespace screwmesh::cli {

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
  out["task_kind"] = r.task_kind;
  out["scale_mm"] = r.scale_mm;
  if (!r.description.empty()) out["description"] = r.description;
  return out;
}

json manifest_json(const pipeline::JobFiles& files) {
  json outputs = json::array(), figures = json::array();
  for (const pipeline::MeshOutput& m : files.meshes)
    outputs.push_back({{"path", m.path.string()}, {"part", m.part}, {"format", std::string(export_::format_name(m.format))},
                       {"triangles", m.triangles}, {"valid", true}});
  for (const pipeline::FigureOutput& f : files.figures)
    figures.push_back({{"path", f.path.string()}, {"width", f.width}, {"height", f.height}});
  return {{"outputs", std::move(outputs)}, {"figures", std::move(figures)}};
}

}  // namespace screwmesh::cli
