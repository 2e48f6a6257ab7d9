// report.html (issue 18): its cells hold report.json's values exactly and every value is shown;
// a residual over its tolerance is marked failed; text is escaped; the run's page holds its
// report.json (its writing: tests/output/test_write_report.cpp).
// The page in a real browser: tests/report/report_browser.js (ctest report_browser).
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "cli_runner.h"
#include "screwmesh/report/report_guide.h"
#include "screwmesh/report/report_html.h"
#include "scratch_dir.h"
#include "screwmesh/spec/json_units.h"
#include "screwmesh/spec/synthesis_json.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A report as report_json writes one: the synthesis of Tsai and Roth's task (samples/default.json)
// and an assembly with numbers whose shortest spelling is long.
json synthesis_report() {
  const json task = json::parse(slurp(fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "default.json"))["task"];
  json report = {{"synthesis", spec::compute_synth(task)}, {"task_kind", "relative_screws"}, {"scale_mm", 20.0}};
  report["assembly"] = {{"samples", 36},
                        {"full_turn", false},
                        {"collision_free_ranges_deg", {{160.0, 289.99999999999994}, {330.0, 450.0}}},
                        {"input_angle_deg", 225.0},
                        {"min_clearance_mm", 0.1 + 0.2},
                        {"certified", true},
                        {"some_new_number", -0.0}};
  return report;
}

json manifest() {
  return {{"outputs", {{{"path", "link 1#.stl"}, {"part", "link-1"}, {"format", "stl"}, {"triangles", 696}, {"valid", true}}}},
          {"figures", {{{"path", "figures/a.png"}, {"width", 640}, {"height", 360}}}}};
}

std::string page_of(const json& report, const json& spec = {{"description", "d"}, {"task", {{"k", 1}}}}) {
  return report::report_html({spec, report, manifest(), report::ReportView{"motion.glb", true, {0.0, 1.0}, ""}, true,
                              {{"synthesis", spec::synthesis_units()}}});
}

// Every (pointer, full text) of a cell naming a pointer into report.json: the value on hover (its
// title) when the cell shows fewer digits, else the cell's text.
std::vector<std::pair<std::string, std::string>> cells(const std::string& html) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::regex cell(R"re(data-ptr="([^"]*)"(?: title="([^"]*)")?>([^<]*)</td>)re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), cell); it != std::sregex_iterator(); ++it)
    out.emplace_back((*it)[1], (*it)[2].matched ? (*it)[2] : (*it)[3]);
  return out;
}

// Every leaf of j (an array of numbers counts as one), as report_tables.cpp walks it.
void leaves(const json& j, const std::string& ptr, std::set<std::string>& out) {
  const bool numbers = j.is_array() && !j.empty() && std::all_of(j.begin(), j.end(), [](const json& e) { return e.is_number(); });
  if (j.is_object())
    for (const auto& [k, v] : j.items()) leaves(v, ptr + "/" + k, out);
  else if (j.is_array() && !numbers && !j.empty())
    for (std::size_t i = 0; i < j.size(); ++i) leaves(j[i], ptr + "/" + std::to_string(i), out);
  else
    out.insert(ptr);
}

TEST(ReportHtml, CellsHoldReportJsonsValuesExactlyAndShowEveryOne) {
  const json report = synthesis_report();
  const auto shown = cells(page_of(report));
  ASSERT_GT(shown.size(), 80u);
  std::set<std::string> pointers;
  for (const auto& [ptr, text] : shown) {
    const json& v = report.at(json::json_pointer(ptr));
    // The text parses back to the very same double (bit for bit, -0.0 included), not a rounding.
    if (v.is_string()) EXPECT_EQ(text, v.get<std::string>()) << ptr;
    else EXPECT_EQ(json::parse(text).dump(), v.dump()) << ptr << " shows " << text;
    pointers.insert(ptr);
  }
  std::set<std::string> all;
  leaves(report, "", all);
  all.erase("/task_kind");  // in the task section, as text
  for (const std::string& p : all) EXPECT_TRUE(pointers.count(p)) << p << " is not shown";
  EXPECT_TRUE(pointers.count("/assembly/min_clearance_mm"));
  // Issue 27: shown to the digits that matter, the full value on hover; residuals as magnitudes.
  const std::string page = page_of(report);
  EXPECT_NE(page.find(" title=\"0.30000000000000004\">0.3</td>"), std::string::npos);
  EXPECT_EQ(page.find(">0.30000000000000004</td>"), std::string::npos);
  const std::regex residual(R"re(data-ptr="[^"]*residual[^"]*"(?: title="[^"]*")?>(-?[0-9]\.[0-9]e[-+][0-9]+)</td>)re");
  EXPECT_TRUE(std::regex_search(page, residual)) << "a residual in scientific notation";
}

// Issue 27: the least clearance leaves the joints' own gaps apart, and the page says so.
TEST(ReportHtml, TheLeastClearanceSaysTheJointsGapsAreApart) {
  const std::string page = page_of(synthesis_report());
  EXPECT_NE(page.find("id=\"joint-gaps\""), std::string::npos);
  EXPECT_NE(page.find("the joints' own gaps aside"), std::string::npos);
}

// Issue 27: what the printed parts are, the printability verdict in words, how to use the coupon.
TEST(ReportHtml, ThePrintedPartsAreExplained) {
  const json report = {{"print", {{"verdict", "fused"}, {"written", false}, {"refusal", "link-1 <fuses>"}}},
                       {"kit", {{"parts", json::array({{{"verdict", "free"}}, {{"verdict", "needs support"}}})}, {"written", false}}}};
  const json files = {{"outputs", json::array({{{"part", "assembly"}}, {{"part", "clearance-coupon"}}})}};
  const std::string guide = report::parts_guide(report, files);
  for (const char* words : {"<code>assembly.*</code>", "would fuse", "<b>not written</b>: link-1 &lt;fuses&gt;",
                            "1 of 2 parts print free", "<b>Print it first</b>", "<code>clearance_mm</code>"})
    EXPECT_NE(guide.find(words), std::string::npos) << words;
  EXPECT_EQ(report::parts_guide(json::object(), {{"outputs", json::array({{{"part", "link-1"}}})}}), "");
}

TEST(ReportHtml, ResidualsAreMarkedAgainstTheirTolerance) {
  json report = synthesis_report();
  const std::string good = page_of(report);
  EXPECT_NE(good.find("id=\"verdict\">Every residual is within its tolerance"), std::string::npos);
  EXPECT_EQ(good.find("✗ fail"), std::string::npos);
  // A length residual over 1e-9 × max(1, scale) fails; the same as a dimensionless one at 1e-10 passes.
  const double scale = report["synthesis"]["scale"].get<double>();
  report["synthesis"]["bennett"]["residuals"]["crank_lengths"] = 1.5e-9 * scale;
  report["synthesis"]["bennett"]["residuals"]["twists"] = 1e-10;
  const std::string bad = page_of(report);
  EXPECT_NE(bad.find("id=\"verdict\">A residual exceeds its tolerance"), std::string::npos);
  EXPECT_EQ(std::count(bad.begin(), bad.end(), '\n'), std::count(good.begin(), good.end(), '\n')) << "no row added";
  const auto mark = [&](const std::string& key) {
    const std::regex row(key + "\"[^>]*>[^<]*</td><td class=\"num tolerance\">[^<]*</td><td class=\"(pass|fail)\">");
    std::smatch m;
    return std::regex_search(bad, m, row) ? m[1].str() : "none";
  };
  EXPECT_EQ(mark("crank_lengths"), "fail");
  EXPECT_EQ(mark("twists"), "pass");
  EXPECT_EQ(mark("link_lengths"), "pass");
}

TEST(ReportHtml, TextIsEscapedAndPathsAreLinks) {
  const std::string html = page_of(synthesis_report(), {{"description", "<script>alert('x')</script> & \"y\""}, {"task", {}}});
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;y&quot;"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"link%201%23.stl\">link 1#.stl</a>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"figures/a.png\""), std::string::npos);
  EXPECT_NE(html.find("data-manifest=\"/outputs/0/triangles\">696</td>"), std::string::npos);
}

// The run writes the page from the same values as report.json: its cells hold report.json's.
class RunsReport : public ScratchDir {};

TEST_F(RunsReport, ThePageHoldsItsReportJson) {
  // samples/run_two_screw_cylindroid.json's task, with no figure (the browser test runs the sample)
  json spec = json::parse(slurp(fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "run_two_screw_cylindroid.json"));
  spec["figures"] = json::array();
  std::ofstream(dir / "spec.json") << spec.dump();
  const auto r = run_cli("run '" + (dir / "spec.json").string() + "' --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(slurp(dir / "out" / "report.json"));
  const auto shown = cells(slurp(dir / "out" / "report.html"));
  ASSERT_GT(shown.size(), 10u);
  for (const auto& [ptr, text] : shown) {
    const json& v = report.at(json::json_pointer(ptr));
    EXPECT_EQ(v.is_string() ? json(text).dump() : json::parse(text).dump(), v.dump()) << ptr;
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "report-assets" / "three-viewer.js")) << "scripts/setup makes the bundle";
}

}  // namespace
}  // namespace screwmesh::test
