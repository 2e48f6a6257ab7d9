// write_report (issue 18): report.html and its assets are staged like every file of the run, the
// 3D view's glb is embedded in base64, and without the three.js bundle the report says there is no
// 3D view; a failed write of the report fails the run and leaves nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "output_folder_fixture.h"
#include "scratch_dir.h"
#include "simple_meshes.h"
#include "screwmesh/output/write_report.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(WriteReportText, Base64IsRfc4648) {
  EXPECT_EQ(output::base64(""), "");
  EXPECT_EQ(output::base64("f"), "Zg==");
  EXPECT_EQ(output::base64("fo"), "Zm8=");
  EXPECT_EQ(output::base64("foo"), "Zm9v");
  EXPECT_EQ(output::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(output::base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

class WriteReport : public ScratchDir {
 protected:
  pipeline::Model model() const {
    pipeline::Model m;
    m.parts.push_back({"cylindroid", box_mesh({0, 0, 0}, {10, 20, 30}), {0.8, 0.3, 0.2}});
    return m;
  }
  void write(const char* bundle) {
    if (bundle) ::setenv("SCREWMESH_REPORT_BUNDLE", bundle, 1);
    core::AtomicOutput out;
    output::write_report(dir, {{"task", {}}}, {{"scale_mm", 1.0}}, {{"outputs", json::array()}, {"figures", json::array()}},
                      model(), out);
    EXPECT_FALSE(fs::exists(dir / "report.html")) << "nothing appears before the commit";
    out.commit();
    ::unsetenv("SCREWMESH_REPORT_BUNDLE");
  }
};

TEST_F(WriteReport, StagesThePageTheBundleAndTheViewsGlb) {
  std::ofstream(dir / "bundle.js") << "window.SCREWMESH_THREE = {};\n";
  write((dir / "bundle.js").c_str());
  EXPECT_EQ(slurp(dir / "report-assets" / "three-viewer.js"), "window.SCREWMESH_THREE = {};\n");
  const std::string glb = slurp(dir / "report-assets" / "view.glb");
  ASSERT_EQ(glb.substr(0, 4), "glTF");
  const std::string view = slurp(dir / "report-assets" / "view.js");
  EXPECT_NE(view.find("\"glb\":\"" + output::base64(glb) + "\""), std::string::npos) << "the same glb, in base64";
  EXPECT_NE(view.find("\"moves\":false"), std::string::npos);
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("<script src=\"report-assets/three-viewer.js\"></script>"), std::string::npos);
  EXPECT_NE(html.find("This task has no linkage."), std::string::npos);
}

TEST_F(WriteReport, WithoutTheBundleThePageSaysThereIsNo3DView) {
  write((dir / "no-such-bundle.js").c_str());
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("id=\"no-view\""), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "report-assets" / "three-viewer.js"));
  EXPECT_FALSE(fs::exists(dir / "report-assets" / "view.js"));
}


// The report is written like every file of the run: a write of it that fails (here the 640 KB
// bundle over a 100 KB file size limit, after every mesh and figure was written) fails the run,
// naming the file, and leaves no DIR; with the bundle elsewhere (SCREWMESH_REPORT_BUNDLE) the
// same run writes the page without the 3D view.
class ReportInTheRun : public OutputFolderTest {};

TEST_F(ReportInTheRun, AFailedWriteOfTheReportFailsTheRunAndLeavesNothing) {
  const fs::path spec = write("s.json", small_spec(R"("stl")"));
  expect_fault(run(q(spec), dir / "out", "ulimit -f 100;"), 1, (dir / "out" / "report-assets" / "three-viewer.js").string());
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto r = run(q(spec), dir / "out", "ulimit -f 100; SCREWMESH_REPORT_BUNDLE=/nonexistent/three-viewer.js");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(dir / "out" / "report.html").find("id=\"no-view\""), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out" / "report-assets" / "three-viewer.js"));
}

}  // namespace
}  // namespace screwmesh::test
