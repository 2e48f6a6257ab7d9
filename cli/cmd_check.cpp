// screwmesh check FILE... (or - for standard input): the validity of mesh files (docs/cli.md), and
// with --print their printability. Every file is read before any output, so that an unreadable
// file gives exit 2 and one error line, not a partial report.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "screwmesh/export/import_mesh.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/print_analysis.h"
#include "subcommands.h"

namespace screwmesh::cli {

json mesh_validity_json(const std::string& path, const mesh::MeshValidity& v) {
  return {{"path", path},
          {"triangles", v.triangles},
          {"closed", v.closed},
          {"manifold", v.manifold},
          {"outward", v.outward},
          {"self_intersecting", v.self_intersecting},
          {"volume", v.volume},
          {"valid", v.valid},
          {"degenerate_faces", v.degenerate_faces},
          {"components", v.components},
          {"genus", v.genus}};
}

namespace {

// The contract's "print" of one file: the verdict, each part's areas (mm²) and islands, and the
// least gap between parts (null with one part).
json print_analysis_json(const mesh::PrintAnalysis& a) {
  json parts = json::array();
  for (const mesh::PartPrintability& p : a.parts)
    parts.push_back({{"bed_contact_mm2", p.bed_contact_mm2},
                     {"overhang_over_bed_mm2", p.overhang_over_bed_mm2},
                     {"overhang_over_part_mm2", p.overhang_over_part_mm2},
                     {"fused_mm2", p.fused_mm2},
                     {"sag_mm2", p.sag_mm2},
                     {"floating_islands", p.floating_islands}});
  return {{"verdict", std::string(mesh::verdict_name(a.verdict))},
          {"parts", parts},
          {"min_gap_mm", number_or_null(a.min_gap_mm)}};
}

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
  const json files = check_json(meshes, inv.inputs, inv.print);
  std::cout << dumped(json{{"files", files}}) << '\n';
  const bool all_valid = std::all_of(files.begin(), files.end(), [](const json& f) { return f["valid"] == true; });
  return all_valid ? 0 : 3;
}

json check_json(const std::vector<core::TriangleMesh>& meshes, const std::vector<std::string>& paths, bool print) {
  json files = json::array();
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const mesh::MeshValidity v = mesh::check_mesh(meshes[i]);
    files.push_back(mesh_validity_json(paths[i], v));
    // A mesh with an index out of range or a coordinate not finite cannot be measured: "print": null.
    if (print)
      files.back()["print"] = v.bad_indices == 0 && v.non_finite_vertices == 0
                                  ? print_analysis_json(mesh::analyze_print(meshes[i]))
                                  : json(nullptr);
  }
  return files;
}

}  // namespace screwmesh::cli
