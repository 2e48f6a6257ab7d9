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
    out["assembly"] = {{"samples", r.assembly->samples},
                       {"full_turn", r.assembly->full_turn},
                       {"collision_free_ranges_deg", ranges},
                       {"input_angle_deg", r.assembly->input_angle_deg}};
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
