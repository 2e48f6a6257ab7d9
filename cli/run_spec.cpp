#include "run_spec.h"

#include <algorithm>
#include <cstdio>

#include "screwmesh/core/input_error.h"

namespace screwmesh::cli {

using core::InputError;

const std::vector<std::string>& task_kinds() {
  static const std::vector<std::string> kinds = {"positions", "relative_screws", "line_displacement",
                                                 "screws", "bennett"};
  return kinds;
}

std::vector<std::string> default_solids(const std::string& task_kind) {
  if (task_kind == "line_displacement" || task_kind == "screws") return {"cylindroid", "cylindroid-strings"};
  return {"cylindroid", "tetrahedron", "links", "assembly"};
}

namespace {

const std::vector<std::string> kSolids = {"cylindroid", "cylindroid-strings", "tetrahedron",
                                          "tetrahedron-frame", "links", "assembly"};
const std::vector<std::string> kFormats = {"stl", "stl-ascii", "obj", "ply", "glb", "3mf"};
const std::vector<std::string> kViews = {"isometric", "front", "top", "side"};

std::string one_of(const json& j, const std::string& path, const std::vector<std::string>& allowed) {
  if (!j.is_string()) throw InputError(path, "expected a string");
  const std::string s = j.get<std::string>();
  if (std::find(allowed.begin(), allowed.end(), s) != allowed.end()) return s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw InputError(path, "\"" + s + "\" is not one of " + list);
}

std::vector<std::string> list_of(const json& j, const std::string& path, const std::vector<std::string>& allowed) {
  if (!j.is_array()) throw InputError(path, "expected an array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    std::string s = one_of(j[i], index_path(path, i), allowed);
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(std::move(s));
  }
  return out;
}

double positive(const json& j, const std::string& path) {
  const double x = read_number(j, path);
  if (!(x > 0.0)) throw InputError(path, "must be positive");
  return x;
}

int pixels(const json& j, const std::string& path) {
  const double x = read_number(j, path);
  if (x < 1 || x > 16384 || x != std::floor(x)) throw InputError(path, "expected an integer in [1, 16384]");
  return static_cast<int>(x);
}

FigureSpec parse_figure(const json& j, const std::string& path, std::size_t index) {
  check_keys(j, path, {"name", "preset", "view", "width", "height", "samples", "transparent", "frames"});
  FigureSpec f;
  const json& preset = require(j, path, "preset");
  if (!preset.is_string() || preset.get<std::string>().empty())
    throw InputError(child_path(path, "preset"), "expected a preset name");
  f.preset = preset.get<std::string>();
  f.name = f.preset + "-" + std::to_string(index + 1);
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw InputError(child_path(path, "name"), "expected a string");
    f.name = j["name"].get<std::string>();
  }
  if (f.name.empty() || f.name[0] == '.' || f.name.find_first_of("/\\") != std::string::npos)
    throw InputError(child_path(path, "name"), "must be a plain file stem");
  if (j.contains("view")) f.view = one_of(j["view"], child_path(path, "view"), kViews);
  if (j.contains("width")) f.width = pixels(j["width"], child_path(path, "width"));
  if (j.contains("height")) f.height = pixels(j["height"], child_path(path, "height"));
  if (j.contains("samples")) {
    const double n = read_number(j["samples"], child_path(path, "samples"));
    if (n < 1 || n > 4096 || n != std::floor(n)) throw InputError(child_path(path, "samples"), "expected an integer in [1, 4096]");
    f.samples = static_cast<int>(n);
  }
  if (j.contains("transparent")) {
    if (!j["transparent"].is_boolean()) throw InputError(child_path(path, "transparent"), "expected true or false");
    f.transparent = j["transparent"].get<bool>();
  }
  if (j.contains("frames")) {
    const double n = read_number(j["frames"], child_path(path, "frames"));
    if (n < 1 || n > 720 || n != std::floor(n)) throw InputError(child_path(path, "frames"), "expected an integer in [1, 720]");
    f.frames = static_cast<int>(n);
  }
  return f;
}

// A run renders at most this many pixel samples (width × height × samples × frames, summed over
// its figures): about 2 billion rays, a few minutes on two cores (docs/spec.md, "Limits").
constexpr double kMaxPixelSamples = 1073741824.0;  // 2^30

void require_bounded_rendering(const std::vector<FigureSpec>& figures) {
  double total = 0.0;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const FigureSpec& f = figures[i];
    total += double(f.width) * f.height * f.samples * std::max(f.frames, 1);
    if (total > kMaxPixelSamples) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "the figures up to this one need %.3g pixel samples (width × height × samples × frames); "
                    "the limit is %.3g a run",
                    total, kMaxPixelSamples);
      throw InputError(index_path("figures", i), text);
    }
  }
}

}  // namespace

RunSpec parse_run_spec(const json& j) {
  check_keys(j, "", {"description", "task", "solids", "formats", "figures", "scale_mm", "thickness_mm",
                     "clearance_mm", "chordal_error_mm", "assembly_angle_deg"});
  RunSpec s;
  if (j.contains("description")) {
    if (!j["description"].is_string()) throw InputError("description", "expected a string");
    s.description = j["description"].get<std::string>();
  }
  const json& task = require(j, "", "task");
  if (!task.is_object() || task.size() != 1)
    throw InputError("task", "expected an object with exactly one of positions, relative_screws, "
                             "line_displacement, screws, bennett");
  s.task_kind = one_of(json(task.begin().key()), "task", task_kinds());
  s.task = task.begin().value();
  s.solids = j.contains("solids") ? list_of(j["solids"], "solids", kSolids) : default_solids(s.task_kind);
  s.formats = j.contains("formats") ? list_of(j["formats"], "formats", kFormats)
                                    : std::vector<std::string>{"stl", "3mf", "glb", "obj"};
  if (j.contains("figures")) {
    const json& figs = j["figures"];
    if (!figs.is_array()) throw InputError("figures", "expected an array of figure objects");
    for (std::size_t i = 0; i < figs.size(); ++i) s.figures.push_back(parse_figure(figs[i], index_path("figures", i), i));
    require_bounded_rendering(s.figures);
  }
  if (j.contains("scale_mm")) s.scale_mm = positive(j["scale_mm"], "scale_mm");
  if (j.contains("thickness_mm")) s.thickness_mm = positive(j["thickness_mm"], "thickness_mm");
  if (j.contains("clearance_mm")) s.clearance_mm = positive(j["clearance_mm"], "clearance_mm");
  if (j.contains("chordal_error_mm")) s.chordal_error_mm = positive(j["chordal_error_mm"], "chordal_error_mm");
  if (j.contains("assembly_angle_deg")) s.assembly_angle_deg = read_number(j["assembly_angle_deg"], "assembly_angle_deg");
  return s;
}

}  // namespace screwmesh::cli
