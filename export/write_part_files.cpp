#include "screwmesh/export/write_part_files.h"

#include <cctype>
#include <set>

#include "screwmesh/export/export_error.h"
#include "screwmesh/export/write_mesh.h"

namespace screwmesh::io {

std::string file_name(const std::string& stem, MeshFormat f) {
  std::string name = stem;
  for (char& c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '.' || c == '_' || c == '-') || u >= 0x80) c = '_';
  }
  if (f == MeshFormat::stl_ascii) name += "-ascii";
  return name + std::string(extension(f));
}

std::vector<WrittenFile> write_part_files(std::span<const geom::Part> parts, const std::filesystem::path& dir,
                                          std::span<const MeshFormat> formats, const std::string& assembly_name,
                                          AtomicOutput& out) {
  std::vector<WrittenFile> written;
  std::set<std::string> names;
  auto write = [&](std::span<const geom::Part> scene, const std::string& name, MeshFormat f) {
    const std::string file = file_name(name, f);
    if (!names.insert(file).second) throw ExportError((dir / file).string() + ": two outputs share this name");
    const std::size_t triangles = write_mesh(scene, dir / file, f, out);
    written.push_back({dir / file, name, f, triangles});
  };
  for (const MeshFormat f : formats) {
    for (const geom::Part& part : parts) write(std::span(&part, 1), part.name, f);
    if (!assembly_name.empty()) write(parts, assembly_name, f);
  }
  return written;
}

}  // namespace screwmesh::io
