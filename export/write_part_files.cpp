#include "screwmesh/export/write_part_files.h"

#include <cctype>
#include <set>

#include <tbb/parallel_for.h>

#include "screwmesh/core/error.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

std::string file_name(const std::string& stem, MeshFormat f) {
  std::string name = stem;
  for (char& c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '.' || c == '_' || c == '-') || u >= 0x80) c = '_';
  }
  if (f == MeshFormat::stl_ascii) name += "-ascii";
  return name + std::string(extension(f));
}

std::vector<WrittenFile> write_part_files(std::span<const core::Part> parts, const std::filesystem::path& dir,
                                          std::span<const MeshFormat> formats, core::AtomicOutput& out) {
  struct Job {
    const core::Part* part;
    WrittenFile file;
  };
  std::vector<Job> jobs;
  std::set<std::string> names;
  for (const MeshFormat f : formats)
    for (const core::Part& part : parts) {
      const std::string file = file_name(part.name, f);
      if (!names.insert(file).second) throw core::OutputError((dir / file).string() + ": two outputs share this name");
      jobs.push_back({&part, {dir / file, part.name, f, 0}});
    }
  // Every file on its own: in parallel, each to its own temporary; the list keeps its order.
  tbb::parallel_for(std::size_t(0), jobs.size(), [&](std::size_t i) {
    Job& j = jobs[i];
    j.file.triangles = write_mesh(std::span(j.part, 1), j.file.path, j.file.format, out);
  });
  std::vector<WrittenFile> written;
  for (Job& j : jobs) written.push_back(std::move(j.file));
  return written;
}

}  // namespace screwmesh::export_
