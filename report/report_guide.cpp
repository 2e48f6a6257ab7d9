#include "screwmesh/report/report_guide.h"

#include <set>

#include "screwmesh/report/html_text.h"

namespace screwmesh::report {

namespace {

using nlohmann::json;

// The verdict of a printability analysis in words: whether it needs support.
std::string verdict_words(const json& analysis) {
  const std::string v = analysis.value("verdict", "");
  if (v == "free") return "prints free: no surface steeper than 45° over the bed or another part, no island, no support";
  if (v == "needs support") return "needs support under an overhang or an island";
  if (v == "fused") return "would fuse: a surface facing down lies within 1 mm above another part";
  return v.empty() ? "not analysed" : html_escape(v);
}

std::string print_words(const json& report) {
  std::string out = "<li><b><code>print.*</code></b>: the four links assembled for one print-in-place job. ";
  if (!report.contains("print")) return out + "This run did not ask for it.</li>\n";
  const json& p = report["print"];
  out += "The printability analysis (FDM, +Z up, the lowest point on the bed) finds that it " + verdict_words(p) + ". ";
  if (p.value("written", false)) return out + "It was written.</li>\n";
  return out + "So it was <b>not written</b>" +
         (p.contains("refusal") ? ": " + html_escape(p["refusal"].get<std::string>()) : std::string(".")) +
         " Print the links apart (<code>link-N.*</code>) or the bolted <code>kit</code> instead.</li>\n";
}

std::string kit_words(const json& report) {
  if (!report.contains("kit")) return "";
  const json& k = report["kit"];
  std::string out = "<li><b><code>kit-link-N.*</code></b>: the links for bolted joints, each turned to print alone; "
                    "the screws, washers and nuts are in report.json's <code>kit.bill_of_materials</code>. ";
  std::size_t free = 0, parts = 0;
  if (k.contains("parts"))
    for (const json& part : k["parts"]) {
      ++parts;
      free += part.value("verdict", "") == "free";
    }
  out += std::to_string(free) + " of " + std::to_string(parts) + " parts print free (no support); ";
  return out + (k.value("written", false) ? "written." : "not written.") + "</li>\n";
}

}  // namespace

std::string parts_guide(const json& report, const json& manifest) {
  std::set<std::string> parts;
  for (const json& o : manifest["outputs"]) parts.insert(o.value("part", ""));
  std::string items;
  if (parts.count("assembly"))
    items += "<li><b><code>assembly.*</code></b>: the four links at the assembly pose as one file, to look at or "
             "to check the fit (the print-in-place layout is <code>print</code>).</li>\n";
  if (report.contains("print") || parts.count("print")) items += print_words(report);
  items += kit_words(report);
  if (parts.count("clearance-coupon"))
    items += "<li><b><code>clearance-coupon.*</code></b>: five pin-in-hole joints at 0.15, 0.2, 0.25, 0.3 and "
             "0.4 mm radial clearance, marked by 1 … 5 dots. <b>Print it first</b>, on the printer and material "
             "you will use; turn each joint by hand, take the smallest clearance that turns freely, and set "
             "<code>clearance_mm</code> to it in the spec before printing the links.</li>\n";
  if (items.empty()) return "";
  return "<h3>What the printed parts are</h3>\n<ul id=\"parts-guide\">\n" + items + "</ul>\n";
}

}  // namespace screwmesh::report
