// check_json: the `check` subcommand's report of meshes (docs/cli.md, "check").
#include "screwmesh/spec/check_json.h"

#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/mesh/print_analysis.h"

namespace screwmesh::spec {

namespace {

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

// The contract's "print" of one file: the verdict, each part's areas (mm²) and islands, and the
// least gap between parts (null with one part).
json print_analysis_json(const mesh::PrintAnalysis& a) {
  json parts = json::array();
  for (const mesh::PartPrintability& p : a.parts)
    parts.push_back(part_print_json(p));
  return {{"verdict", std::string(mesh::verdict_name(a.verdict))},
          {"parts", parts},
          {"min_gap_mm", number_or_null(a.min_gap_mm)}};
}

}  // namespace

json part_print_json(const mesh::PartPrintability& p) {
  return {{"bed_contact_mm2", p.bed_contact_mm2},
          {"overhang_over_bed_mm2", p.overhang_over_bed_mm2},
          {"overhang_over_part_mm2", p.overhang_over_part_mm2},
          {"fused_mm2", p.fused_mm2},
          {"sag_mm2", p.sag_mm2},
          {"floating_islands", p.floating_islands},
          {"overhanging_edges_mm", p.overhanging_edges_mm}};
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

}  // namespace screwmesh::spec
