#include "screwmesh/output/write_report.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "screwmesh/report/report_html.h"
#include "screwmesh/report/report_json.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/output/write_text.h"

#ifndef SCREWMESH_REPORT_BUNDLE
#define SCREWMESH_REPORT_BUNDLE ""
#endif

namespace screwmesh::output {

using report::ReportPage;
using report::ReportView;
using report::kReportAssets;
using report::report_html;
using spec::dumped;

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in && !in.eof()) throw core::OutputError(path.string() + ": cannot be read");
  return s.str();
}

// The view and its glb's bytes: the motion when there is one, else the solids (staged as
// report-assets/view.glb through out, read back from its temporary).
std::optional<ReportView> choose_view(const fs::path& dir, const pipeline::Model& model, core::AtomicOutput& out,
                                      std::string& glb) {
  if (model.motion && fs::is_regular_file(dir / "motion.glb")) {
    glb = read_bytes(dir / "motion.glb");
    return ReportView{"motion.glb", true, model.motion->theta_deg, ""};
  }
  const std::vector<core::Part>& parts = model.assembly.empty() ? model.parts : model.assembly;
  if (parts.empty()) return std::nullopt;
  const fs::path path = dir / kReportAssets / "view.glb";
  fs::create_directories(path.parent_path());
  export_::write_mesh(parts, path, export_::MeshFormat::glb, out);
  glb = read_bytes(out.temporary_for(path));
  const std::string why = !model.report.synthesis ? "This task has no linkage."
                           : model.motion ? "motion.glb was not written."
                                          : "The linkage has no motion.glb: its links collide at every input angle tried, "
                                            "or no links were made.";
  return ReportView{std::string(kReportAssets) + "/view.glb", false, {}, why};
}

// report-assets/view.js: window.SCREWMESH_VIEW = {source, moves, theta_deg, glb (base64)}.
std::string view_script(const ReportView& view, const std::string& glb) {
  const json v = {{"source", view.source}, {"moves", view.moves}, {"theta_deg", view.theta_deg}, {"glb", base64(glb)}};
  return "// The 3D view's model for report.html (written by screwmesh run): " + view.source +
         " in base64, so that the page opened from disk needs no fetch.\nwindow.SCREWMESH_VIEW = " + dumped(v, -1) +
         ";\n";
}

}  // namespace

fs::path viewer_bundle() {
  const char* env = std::getenv("SCREWMESH_REPORT_BUNDLE");
  const fs::path path = env && *env ? fs::path(env) : fs::path(SCREWMESH_REPORT_BUNDLE);
  std::error_code ec;
  return !path.empty() && fs::is_regular_file(path, ec) ? path : fs::path();
}

std::string base64(const std::string& bytes) {
  static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t word = 0;
    for (std::size_t k = 0; k < 3; ++k) word = word << 8 | (k < n ? std::uint8_t(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(word >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

void write_report(const fs::path& dir, const json& spec, const json& report, const json& manifest,
                  const pipeline::Model& model, core::AtomicOutput& out) {
  ReportPage page{spec, report, manifest, std::nullopt, false, report::report_units(model.report)};
  const fs::path bundle = viewer_bundle();
  std::string glb;
  page.view = choose_view(dir, model, out, glb);
  if (page.view && !bundle.empty()) {
    fs::create_directories(dir / kReportAssets);
    write_text(dir / kReportAssets / "three-viewer.js", read_bytes(bundle), out);
    write_text(dir / kReportAssets / "view.js", view_script(*page.view, glb), out);
    page.viewer_bundled = true;
  }
  write_text(dir / "report.html", report_html(page), out);
}

}  // namespace screwmesh::output
