#include "step_files.h"

#include "screwmesh/cad/step_writer.h"
#include "screwmesh/core/error.h"
#include "screwmesh/export/write_part_files.h"

namespace screwmesh::output {

std::vector<MeshOutput> step_stage(const pipeline::Model& model, const std::filesystem::path& root, core::AtomicOutput& out) {
  std::vector<std::string> names;
  for (const core::Part& p : model.parts) names.push_back(p.name);
  if (!model.assembly.empty()) names.push_back("assembly");
  std::vector<MeshOutput> rows;
  for (const std::string& name : names) {
    const auto it = model.exact.find(name);
    if (it == model.exact.end()) throw core::InputError("formats", "\"step\" cannot write part \"" + name + "\": it has no exact solid");
    const std::filesystem::path path = root / export_::file_name(name, export_::MeshFormat::step);
    cad::write_step(it->second, name, path, out);
    MeshOutput row;  // no triangles: faces are exact surfaces
    row.path = std::filesystem::relative(path, root);
    row.part = name;
    row.format = export_::MeshFormat::step;
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace screwmesh::output
