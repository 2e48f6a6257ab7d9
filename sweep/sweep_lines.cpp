#include "screwmesh/sweep/sweep_lines.h"

#include <chrono>
#include <cmath>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/spec/json_io.h"
#include "screwmesh/spec/run_spec.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::sweep {

using nlohmann::json;
using spec::RunSpec;
using spec::at_spec_path;
using spec::check_keys;
using spec::parse_run_spec;
using spec::require;

namespace {

using ordered = nlohmann::ordered_json;
constexpr double kToDeg = core::kDegreesPerRadian;

// A task line's keys: the id, one task, and the model options a design depends on.
constexpr const char* kTaskKeys[] = {"id", "positions", "relative_screws", "description", "scale_mm",
                                     "clearance_mm", "axial_clearance_mm", "chordal_error_mm",
                                     "assembly_angle_deg", "kit_screw"};

// The line as JSON, or nullopt when it is not JSON at all.
std::optional<json> parsed(std::string_view text) {
  json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

// A task line's field path for a spec's ("task.relative_screws[1]" → "relative_screws[1]").
core::InputError task_line_error(const core::InputError& e) {
  std::string f = e.field_path;
  if (f.rfind("task.", 0) == 0) f = f.substr(5);
  return core::InputError(f, e.reason);
}

// The task line as a run spec: its task under "task", its options as they are, no solid, format
// or figure (the sweep chooses the solids); parse_run_spec validates it all.
RunSpec spec_of(const json& j) {
  if (!j.is_object()) throw core::InputError("", "a task line is a JSON object {\"id\", \"positions\" | \"relative_screws\", options…}");
  check_keys(j, "", kTaskKeys);
  const json& id = require(j, "", "id");
  if (!id.is_string() || id.get<std::string>().empty()) throw core::InputError("id", "expected a non-empty string");
  const bool positions = j.contains("positions"), screws = j.contains("relative_screws");
  if (positions == screws) throw core::InputError("relative_screws", "give \"positions\" or \"relative_screws\", exactly one");
  json spec = {{"formats", json::array()}, {"solids", json::array()}};
  for (const auto& [key, value] : j.items())
    if (key == "positions" || key == "relative_screws") spec["task"][key] = value;
    else if (key != "id") spec[key] = value;
  try {
    return parse_run_spec(spec);
  } catch (const core::InputError& e) {
    throw task_line_error(e);
  }
}

ordered number_or_null_ordered(double x) { return std::isfinite(x) ? ordered(x) : ordered(nullptr); }

// The result's numbers: those of the synthesis, then of the design and of the print when made.
void add_outcome(ordered& r, const pipeline::SweepOutcome& o) {
  const geom::RRSynthesis& s = o.synthesis;
  r["angles_deg"] = {s.relative_screws[0].angle * kToDeg, s.relative_screws[1].angle * kToDeg};
  r["bennett"] = {{"r", s.bennett.r}, {"rho_deg", s.bennett.rho * kToDeg}, {"p", s.bennett.p}, {"xi_deg", s.bennett.xi * kToDeg}};
  r["relative_residual"] = s.relative_residual;
  if (o.assembly) {
    const pipeline::AssemblyReport& a = *o.assembly;
    double free_deg = 0.0;
    for (const auto& range : a.collision_free_ranges_deg) free_deg += range[1] - range[0];
    r["full_turn"] = a.full_turn;
    r["min_clearance_mm"] = number_or_null_ordered(a.min_clearance_mm);
    r["free_deg"] = a.full_turn ? 360.0 : free_deg;
    r["why_not_full_turn"] = a.full_turn ? ordered(nullptr) : ordered(a.why_not_full_turn);
  } else if (!o.design_refusal.empty()) {
    r["full_turn"] = false;
    r["free_deg"] = 0.0;
    r["why_not_full_turn"] = o.design_refusal;
  }
  if (o.print) {
    const bool analysed = !o.print->analysis.parts.empty();
    r["print"] = {{"verdict", analysed ? ordered(std::string(mesh::verdict_name(o.print->analysis.verdict))) : ordered(nullptr)},
                  {"written", o.print->refusal.empty()},
                  {"refusal", o.print->refusal.empty() ? ordered(nullptr) : ordered(o.print->refusal)}};
  }
}

// The outcome of one task line into r, or the error that refuses it as r's "error".
void evaluate(ordered& r, const std::optional<json>& j, const SweepRun& run) {
  try {
    if (!j) throw core::InputError("", "not JSON");
    const RunSpec spec = spec_of(*j);
    try {
      add_outcome(r, pipeline::sweep_task(spec.job.task, spec.job.model, run.what));
    } catch (const core::InputError& e) {
      throw task_line_error(at_spec_path(e, spec.task_kind));
    }
  } catch (const core::InputError& e) {
    r["error"] = e.what();
  } catch (const std::exception& e) {
    r["error"] = std::string("failed: ") + e.what();
  }
}

// A result line with every value null but the line's, the id's and the error's.
ordered empty_result(std::uint64_t line, const std::string& id, const SweepRun& run) {
  return {{"line", line}, {"id", id.empty() ? ordered(nullptr) : ordered(id)},
          {"what", std::string(pipeline::sweep_what_name(run.what))}, {"error", nullptr},
          {"angles_deg", nullptr}, {"bennett", nullptr}, {"relative_residual", nullptr},
          {"full_turn", nullptr}, {"min_clearance_mm", nullptr}, {"free_deg", nullptr},
          {"why_not_full_turn", nullptr}, {"print", nullptr}};
}

std::string text_of(const ordered& r) { return r.dump(-1, ' ', false, ordered::error_handler_t::replace); }

}  // namespace

std::string sweep_task_id(std::string_view text) {
  const std::optional<json> j = parsed(text);
  if (!j || !j->is_object() || !j->contains("id") || !(*j)["id"].is_string()) return "";
  return (*j)["id"].get<std::string>();
}

std::string sweep_shard_key(std::string_view text, std::uint64_t line) {
  std::string id = sweep_task_id(text);
  return id.empty() ? "line " + std::to_string(line) : id;
}

std::optional<std::string> sweep_refused_line(std::uint64_t line, const SweepRun& run, const std::string& reason) {
  if (!pipeline::in_shard("line " + std::to_string(line), run.shard)) return std::nullopt;
  ordered r = empty_result(line, "", run);
  r["error"] = reason;
  return text_of(r);
}

std::optional<std::string> sweep_result_line(std::string_view text, std::uint64_t line, const SweepRun& run) {
  if (text.find_first_not_of(" \t\r") == std::string_view::npos) return std::nullopt;
  if (!pipeline::in_shard(sweep_shard_key(text, line), run.shard)) return std::nullopt;
  const std::optional<json> j = parsed(text);
  const std::string id = sweep_task_id(text);
  const auto start = std::chrono::steady_clock::now();
  ordered r = empty_result(line, id, run);
  evaluate(r, j, run);
  if (run.timed) r["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return text_of(r);
}

std::string random_task_line(std::uint64_t seed, std::uint64_t index) {
  const pipeline::RandomSweepTask t = pipeline::random_sweep_task(seed, index);
  auto displacement = [](const geom::FiniteScrew& s, double angle_deg) {
    return ordered{{"direction", {s.axis.x(), s.axis.y(), s.axis.z()}},
                   {"point", {s.point.x(), s.point.y(), s.point.z()}},
                   {"angle_deg", angle_deg},
                   {"translation", s.translation}};
  };
  // The id built by appending: GCC 12 warns falsely (-Wrestrict) on "s" + std::string.
  std::string id = "s";
  id += std::to_string(seed);
  id += '-';
  id += std::to_string(index);
  const ordered line = {{"id", id},
                        {"relative_screws", {displacement(t.task.s12, t.angle12_deg), displacement(t.task.s13, t.angle13_deg)}}};
  return line.dump();
}

}  // namespace screwmesh::sweep
