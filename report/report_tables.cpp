#include "screwmesh/report/report_tables.h"

#include <algorithm>
#include <cmath>

#include "screwmesh/report/html_text.h"
#include "screwmesh/spec/json_units.h"

namespace screwmesh::report {

using spec::dumped;

namespace {

using Ptr = json::json_pointer;

std::string header_row(const std::vector<std::string>& header) {
  std::string out = "<tr>";
  for (const std::string& h : header) out += "<th>" + h + "</th>";
  return out + "</tr>\n";
}

// The largest magnitude of a number or of an array of numbers.
double magnitude(const json& v) {
  if (v.is_number()) return std::abs(v.get<double>());
  double m = 0.0;
  if (v.is_array())
    for (const json& e : v) m = std::max(m, magnitude(e));
  return m;
}

// Every leaf of v under ptr: a number, bool, string or null, or an array of numbers (a vector,
// a matrix row or a range: one value), in report.json's order.
void leaves(const json& v, const std::string& ptr, std::vector<std::string>& out) {
  const bool numbers = v.is_array() && !v.empty() && std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_number(); });
  if (v.is_object()) {
    for (const auto& [key, child] : v.items()) leaves(child, ptr + "/" + key, out);
  } else if (v.is_array() && !numbers && !v.empty()) {
    for (std::size_t i = 0; i < v.size(); ++i) leaves(v[i], ptr + "/" + std::to_string(i), out);
  } else {
    out.push_back(ptr);
  }
}

}  // namespace

ReportTables::ReportTables(const json& report, const json& units) : report_(report), units_(units) {
  // Residuals of translations are relative to the task's length scale (RRSynthesis::scale).
  if (report_.contains(Ptr("/synthesis/scale"))) length_scale_ = report_.at(Ptr("/synthesis/scale")).get<double>();
}

std::string ReportTables::cell(const std::string& ptr) {
  const Ptr p(ptr);
  if (!report_.contains(p)) return "<td class=\"none\">—</td>";
  shown_.insert(ptr);
  // A vector may wrap between its numbers, a sentence between its words.
  const char* kind = report_.at(p).is_array() ? "num vec" : report_.at(p).is_string() ? "num text" : "num";
  // The digits that matter shown, the full value (report.json's) on hover (issue 27).
  const std::string full = value_text(report_.at(p)), shown = shown_text(report_.at(p), ptr.find("residual") != std::string::npos);
  return std::string("<td class=\"") + kind + "\" data-ptr=\"" + html_escape(ptr) + "\"" +
         (shown == full ? "" : " title=\"" + html_escape(full) + "\"") + ">" + html_escape(shown) + "</td>";
}

std::string ReportTables::table(const std::string& id, const std::string& caption, const std::vector<std::string>& header,
                                const std::vector<std::string>& rows) {
  std::string out = "<table id=\"" + id + "\">\n<caption>" + caption + "</caption>\n" + header_row(header);
  for (const std::string& r : rows) out += "<tr>" + r + "</tr>\n";
  return out + "</table>\n";
}

std::string ReportTables::unit_of(const std::string& ptr) const { return spec::unit_at(units_, ptr); }

std::string ReportTables::key_values(const std::string& id, const std::string& caption, const std::string& prefix,
                                     const std::vector<std::pair<std::string, std::string>>& keys_and_names) {
  std::vector<std::string> rows;
  for (const auto& [key, name] : keys_and_names) {
    const std::string ptr = prefix + "/" + key;
    if (report_.contains(Ptr(ptr))) rows.push_back("<th>" + name + "</th>" + cell(ptr) + "<td>" + unit_of(ptr) + "</td>");
  }
  return table(id, caption, {"", "value", "unit"}, rows);
}

std::string ReportTables::synthesis_tables() {
  const std::string s = "/synthesis";
  std::string out;
  std::vector<std::string> rows;
  for (int i = 0; i < 2; ++i) {
    const std::string p = s + "/relative_screws/" + std::to_string(i);
    rows.push_back("<th>S1" + std::to_string(i + 2) + "</th>" + cell(p + "/direction") + cell(p + "/point") +
                   cell(p + "/angle_deg") + cell(p + "/translation") + cell(p + "/pitch") + cell(p + "/parkin_pitch") +
                   cell(p + "/kind"));
  }
  out += table("relative-screws", "Relative screws of the task (world frame)",
               {"", "direction", "point (u)", "angle (°)", "translation (u)", "pitch (u/rad)", "Parkin pitch (u)", "kind"},
               rows);
  for (const char* frame : {"", "/principal"}) {
    rows.clear();
    for (int i = 0; i < 2; ++i) {
      const std::string d = s + "/dyads/" + std::to_string(i) + frame;
      rows.push_back(std::string("<th>") + (i == 0 ? "dyad 1 (G, W)" : "dyad 2 (H, V)") + "</th>" +
                     cell(d + "/fixed_axis/direction") + cell(d + "/fixed_axis/moment") +
                     cell(d + "/moving_axis/direction") + cell(d + "/moving_axis/moment"));
    }
    out += table(*frame ? "dyads-principal" : "dyads",
                 *frame ? "The dyads in the principal frame of the cylindroid"
                        : "The dyads (world frame; the moving axis where it is at position 1)",
                 {"", "fixed axis direction", "fixed axis moment (u)", "moving axis direction", "moving axis moment (u)"},
                 rows);
  }
  rows.clear();
  for (int i = 0; i < 2; ++i) {
    const std::string y = s + "/dyads/" + std::to_string(i) + "/modified_yu";
    rows.push_back("<th>dyad " + std::to_string(i + 1) + "</th>" + cell(y + "/a") + cell(y + "/b") + cell(y + "/c") +
                   cell(y + "/kappa_deg"));
  }
  out += table("modified-yu", "Modified Yu's coordinates of each dyad", {"", "a (u)", "b (u)", "c (u)", "κ (°)"}, rows);
  rows.clear();
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) {
      const std::string p = s + "/dyads/" + std::to_string(i) + "/positions/" + std::to_string(k);
      rows.push_back("<th>dyad " + std::to_string(i + 1) + ", position " + std::to_string(k + 1) + "</th>" +
                     cell(p + "/theta_deg") + cell(p + "/phi_deg"));
    }
  out += table("joint-angles", "Joint angles that reach each position (fixed joint θ, moving joint φ)",
               {"", "θ (°)", "φ (°)"}, rows);
  out += key_values("bennett", "The Bennett linkage G–W–V–H (eq. 2.2: sin ρ / r = sin ξ / p)", s + "/bennett",
                    {{"r", "r, crank length"}, {"rho_deg", "ρ, crank twist"}, {"p", "p, ground and coupler length"},
                     {"xi_deg", "ξ, ground and coupler twist"}, {"sin_rho_over_r", "sin ρ / r"}, {"sin_xi_over_p", "sin ξ / p"}});
  out += key_values("principal-screws", "Principal screws of the cylindroid of S12, S13 (Parkin pitch)",
                    s + "/principal_frame",
                    {{"pitch_max", "largest pitch"}, {"pitch_min", "smallest pitch"},
                     {"nodal_line/point", "nodal line: centre"}, {"nodal_line/direction", "nodal line: direction"},
                     {"sigma_deg", "σ"}, {"z0", "z0"}, {"transform/0", "principal frame, row 1"},
                     {"transform/1", "principal frame, row 2"}, {"transform/2", "principal frame, row 3"},
                     {"transform/3", "principal frame, row 4"}});
  out += key_values("task-scale", "Length scale of the task", s, {{"scale", "scale"}});
  return out;
}

std::string ReportTables::cylindroid_tables() {
  const std::string c = "/cylindroid";
  std::vector<std::string> rows;
  for (int i = 0; i < 2; ++i) {
    const std::string a = c + "/principal_axes/" + std::to_string(i);
    rows.push_back(std::string("<th>") + (i == 0 ? "largest pitch" : "smallest pitch") + "</th>" + cell(a + "/direction") +
                   cell(a + "/point") + cell(a + "/pitch") + "<td>" + unit_of(a + "/pitch") + "</td>");
  }
  std::string out = table("principal-screws", "Principal screws of the cylindroid",
                          {"", "direction", "point (u)", "pitch", "pitch unit"}, rows);
  out += key_values("cylindroid", "The cylindroid", c,
                    {{"nodal_line/point", "nodal line: centre"}, {"nodal_line/direction", "nodal line: direction"},
                     {"pitch_max", "largest pitch"}, {"pitch_min", "smallest pitch"}, {"ends/0", "end 1"},
                     {"ends/1", "end 2"}, {"d", "d"}, {"h", "h"}, {"beta_deg", "β"}, {"delta_deg", "δ"},
                     {"sigma_deg", "σ"}, {"z0", "z0"}});
  return out;
}

std::string ReportTables::assembly_tables() {
  const std::string a = "/assembly";
  std::string out = key_values("assembly", "The assembly's motion (input angle from the build pose, position 1)", a,
                               {{"full_turn", "turns fully"}, {"why_not_full_turn", "why not a full turn"},
                                {"certified", "certified at every angle, not at samples"},
                                {"min_clearance_mm", "least clearance between two links (the joints' own gaps aside)"},
                                {"min_clearance_at/input_angle_deg", "… at the input angle"},
                                {"min_clearance_at/links", "… between the links"},
                                {"joint_clearance_mm/radial", "joint clearance, radial"},
                                {"joint_clearance_mm/axial", "joint clearance, axial"},
                                {"input_angle_deg", "input angle of the assembly's files"}, {"samples", "angles tried"}});
  if (!report_.contains(Ptr(a + "/min_clearance_mm")))
    out += "<p class=\"note\">This report.json holds no clearance (<code>min_clearance_mm</code>).</p>\n";
  else  // issue 27: links 3 and 4 share a joint whose gaps are smaller than the least clearance
    out += "<p class=\"note\" id=\"joint-gaps\">The least clearance is between parts of two links apart from "
           "their joint: at each joint the pin turns in its mate's ring at its own gaps, the joint clearances "
           "above (radial and axial), which hold at every angle and are not part of that figure.</p>\n";
  std::vector<std::string> rows;
  const json& ranges = report_.at(Ptr(a + "/collision_free_ranges_deg"));
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const std::string r = a + "/collision_free_ranges_deg/" + std::to_string(i);
    rows.push_back("<th>" + std::to_string(i + 1) + "</th>" + cell(r));
  }
  return out + table("collision-free-ranges", "Collision-free ranges of the input angle", {"", "from, to (°)"}, rows);
}

std::string ReportTables::results() {
  std::string out = key_values("units", "Units: lengths are in the task's unit u", "",
                               {{"scale_mm", "millimetres per u (the mesh files' scale)"}});
  if (report_.contains("synthesis")) out += synthesis_tables();
  if (report_.contains("cylindroid")) out += cylindroid_tables();
  if (report_.contains("assembly") && report_["assembly"].contains("collision_free_ranges_deg")) out += assembly_tables();
  return out;
}

std::string ReportTables::residual_row(const std::string& name, const std::string& ptr, const std::string& kind) {
  if (!report_.contains(Ptr(ptr))) return "";
  const double scale = kind == "length" ? std::max(1.0, length_scale_) : kind == "1/length" ? 1.0 / std::min(1.0, length_scale_) : 1.0;
  const double tolerance = kResidualTolerance * scale;
  const bool pass = magnitude(report_.at(Ptr(ptr))) <= tolerance;
  failures_ += pass ? 0 : 1;
  return "<th>" + name + "</th>" + cell(ptr) + "<td class=\"num tolerance\">" + html_escape(dumped(json(tolerance), -1)) +
         "</td><td class=\"" + (pass ? "pass\">✓ pass" : "fail\">✗ fail") + "</td>";
}

std::string ReportTables::proof() {
  std::vector<std::string> rows;
  const auto add = [&rows](const std::string& row) {
    if (!row.empty()) rows.push_back(row);
  };
  const std::string s = "/synthesis";
  if (report_.contains("synthesis")) {
    for (int i = 0; i < 2; ++i) {
      const std::string d = s + "/dyads/" + std::to_string(i);
      const std::string dyad = "dyad " + std::to_string(i + 1);
      for (int k = 0; k < 3; ++k)
        add(residual_row(dyad + " reaches position " + std::to_string(k + 1) + " (D<sub>1" + std::to_string(k + 1) +
                             "</sub>, matrix entries)",
                         d + "/positions/" + std::to_string(k) + "/residual", "length"));
      add(residual_row(dyad + ", eq. 4.21 (rotation)", d + "/design_residuals/rotation", "1"));
      add(residual_row(dyad + ", eq. 4.22 (translation)", d + "/design_residuals/translation", "length"));
      add(residual_row(dyad + ", eq. 4.20 (cylindroid)", d + "/design_residuals/cylindroid", "length"));
    }
    add(residual_row("Bennett: the cranks' lengths |GW| − |HV|", s + "/bennett/residuals/crank_lengths", "length"));
    add(residual_row("Bennett: the links' lengths |GH| − |WV|", s + "/bennett/residuals/link_lengths", "length"));
    add(residual_row("Bennett: the twists (rad)", s + "/bennett/residuals/twists", "1"));
    add(residual_row("Bennett's ratio sin ρ / r − sin ξ / p", s + "/bennett/residuals/bennett_ratio", "1/length"));
    add(residual_row("largest reach residual", s + "/max_residual", "length"));
    add(residual_row("largest reach residual, translations / scale", s + "/relative_residual", "1"));
  }
  if (rows.empty())
    return "<p class=\"note\">This task's report.json holds no residual: its numbers are computed in closed form.</p>\n";
  return table("residuals", "Proof residuals against their tolerances", {"", "residual", "tolerance", ""}, rows);
}

std::string ReportTables::rest() {
  std::vector<std::string> all;
  leaves(report_, "", all);
  std::vector<std::string> rows;
  for (const std::string& ptr : all)
    if (!shown_.count(ptr) && ptr != "/description" && ptr != "/task_kind")
      rows.push_back("<th><code>" + html_escape(ptr) + "</code></th>" + cell(ptr) + "<td>" + unit_of(ptr) + "</td>");
  if (rows.empty()) return "";
  return table("other-numbers", "Every other value of report.json", {"JSON pointer", "value", "unit"}, rows);
}

}  // namespace screwmesh::report
