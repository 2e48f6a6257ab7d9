#pragma once
// ReportTables: the tables of report.html, drawn from report.json's own value (report_json): the
// results with their units, the proof residuals against their tolerances, and last every number
// the tables before did not show. Each value sits in a cell naming its JSON pointer into
// report.json (data-ptr="/synthesis/bennett/p"), printed as report.json prints it (value_text),
// so the page holds report.json's numbers and a test can read them back and compare.
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "screwmesh/geom/bennett_linkage.h"

namespace screwmesh::report {

using nlohmann::json;

// Relative tolerance of a proof residual: |residual| ≤ kResidualTolerance × L for a residual in
// lengths (L = max(1, the task's length scale)), × 1 for one without unit (angles in radians,
// rotation entries), × 1 / min(1, scale) for one in 1/length: Bennett's condition's own
// tolerance, taken from geom (the solver reaches ~1e-15).
inline constexpr double kResidualTolerance = geom::BennettLinkage::kDefaultTolerance;

class ReportTables {
 public:
  // report: report_json's value (its keys "synthesis" / "cylindroid" / "assembly", "scale_mm");
  // units: report_units' declaration of its units (spec/json_units.h).
  ReportTables(const json& report, const json& units);

  // The result tables, with units: for a synthesis the relative screws, the dyads (world and
  // principal frame), Modified Yu's (a, b, c, κ), the joint angles, the Bennett parameters and
  // the principal screws; for a cylindroid its principal screws and numbers; then the assembly
  // (full turn, collision-free ranges, clearance).
  std::string results();
  // The proof residuals, each with its tolerance and a pass/fail mark. all_pass() after it.
  std::string proof();
  // Every value of report.json no table above showed, by pointer: call last.
  std::string rest();

  // Whether every residual proof() listed is within its tolerance.
  bool all_pass() const { return failures_ == 0; }

 private:
  // <td> of the value at ptr (or "—" when report.json has none), marked shown.
  std::string cell(const std::string& ptr);
  // A table: caption, header cells, rows of cells (each already <td>…</td>).
  static std::string table(const std::string& id, const std::string& caption, const std::vector<std::string>& header,
                           const std::vector<std::string>& rows);
  // A two-column table of the values at prefix + "/" + key, each named and with its unit.
  std::string key_values(const std::string& id, const std::string& caption, const std::string& prefix,
                         const std::vector<std::pair<std::string, std::string>>& keys_and_names);
  // The declared unit of the value at ptr (spec::unit_at over units_).
  std::string unit_of(const std::string& ptr) const;
  std::string synthesis_tables();
  std::string cylindroid_tables();
  std::string assembly_tables();
  // One residual row: name, value, tolerance (× `kind`'s scale: "length", "1", "1/length"), mark.
  std::string residual_row(const std::string& name, const std::string& ptr, const std::string& kind);

  const json& report_;
  const json& units_;
  double length_scale_ = 1.0;
  std::set<std::string> shown_;
  int failures_ = 0;
};

}  // namespace screwmesh::report
