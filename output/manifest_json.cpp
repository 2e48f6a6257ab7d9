#include "screwmesh/output/manifest_json.h"

namespace screwmesh::output {

nlohmann::json manifest_json(const JobFiles& files) {
  nlohmann::json outputs = nlohmann::json::array(), figures = nlohmann::json::array();
  for (const MeshOutput& m : files.meshes)
    outputs.push_back({{"path", m.path.string()}, {"part", m.part}, {"format", m.format_label.empty() ? std::string(export_::format_name(m.format)) : m.format_label},
                       {"triangles", m.triangles}, {"valid", true}});
  for (const FigureOutput& f : files.figures)
    figures.push_back({{"path", f.path.string()}, {"width", f.width}, {"height", f.height}});
  return {{"outputs", std::move(outputs)}, {"figures", std::move(figures)}};
}

}  // namespace screwmesh::output
