// screwmesh check FILE... (or - for standard input): the validity of mesh files (docs/cli.md), and
// with --print their printability. Every file is read before any output, so that an unreadable
// file gives exit 2 and one error line, not a partial report.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "screwmesh/core/error.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/spec/check_json.h"
#include "subcommands.h"

namespace screwmesh::cli {

namespace {

// Standard input (once: a second "-" reads nothing), at most one byte over the readers' limit,
// which import_mesh_bytes then refuses: an endless stream is not read to the end.
std::string standard_input() {
  std::string bytes;
  char chunk[65536];
  while (bytes.size() <= export_::kMaxMeshFileBytes && std::cin.read(chunk, sizeof chunk), std::cin.gcount() > 0)
    bytes.append(chunk, std::size_t(std::cin.gcount()));
  return bytes;
}

}  // namespace

int run_check(const Invocation& inv) {
  std::vector<core::TriangleMesh> meshes;
  meshes.reserve(inv.inputs.size());
  for (const auto& path : inv.inputs)  // InputError(path) → exit 2
    meshes.push_back(path == "-" ? export_::import_mesh_bytes(standard_input(), "-") : export_::import_mesh(path));
  const spec::json files = spec::check_json(meshes, inv.inputs, inv.print);
  std::cout << spec::dumped(spec::json{{"files", files}}) << '\n';
  const bool all_valid = std::all_of(files.begin(), files.end(), [](const spec::json& f) { return f["valid"] == true; });
  return all_valid ? 0 : core::exit_code(core::ErrorKind::invalid_mesh);
}

}  // namespace screwmesh::cli
