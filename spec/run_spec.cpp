#include "screwmesh/spec/run_spec.h"

#include <algorithm>
#include <cstdio>

#include "screwmesh/spec/figure_page_spec.h"
#include "screwmesh/spec/read_task.h"
#include "screwmesh/figures/figure_presets.h"
#include "screwmesh/raytrace/figure.h"
#include "screwmesh/core/error.h"

namespace screwmesh::spec {

using core::InputError;

namespace {

// The names of a registry, as the spec spells them.
template <class Range, class Name>
std::vector<std::string> names_of(const Range& r, Name name) {
  std::vector<std::string> out;
  for (const auto& x : r) out.emplace_back(name(x));
  return out;
}
const std::vector<std::string> kTaskKinds = names_of(pipeline::task_kinds(), [](const auto& k) { return k.name; });
const std::vector<std::string> kSolids = names_of(pipeline::all_solids(), pipeline::solid_name);
const std::vector<std::string> kFormats = names_of(export_::spec_formats(), export_::format_name);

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

double non_negative(const json& j, const std::string& path) {
  const double x = read_number(j, path);
  if (!(x >= 0.0)) throw InputError(path, "must not be negative");
  return x;
}

int pixels(const json& j, const std::string& path) {
  const double x = read_number(j, path);
  if (x < 1 || x > 16384 || x != std::floor(x)) throw InputError(path, "expected an integer in [1, 16384]");
  return static_cast<int>(x);
}

pipeline::FigureRequest parse_figure(const json& j, const std::string& path, std::size_t index) {
  check_keys(j, path, {"name", "preset", "view", "width", "height", "samples", "transparent", "frames", "format",
                       "size_mm", "dpi", "labels", "legend", "font_pt", "opacity"});
  pipeline::FigureRequest f;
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
  if (j.contains("view")) f.view = raytrace::View::named(one_of(j["view"], child_path(path, "view"), raytrace::View::names()));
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
  read_figure_page(j, path, f);  // format, size_mm, dpi, labels, legend, font_pt, opacity
  return f;
}

// A run renders at most this many pixel samples (width × height × samples × frames, summed over
// its figures): about 2 billion rays, a few minutes on two cores (docs/spec.md, "Limits").
constexpr double kMaxPixelSamples = 1073741824.0;  // 2^30

void require_bounded_rendering(const std::vector<pipeline::FigureRequest>& figures) {
  double total = 0.0;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const pipeline::FigureRequest& f = figures[i];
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

// The files a figure writes: figures/STEM.EXT, or STEM-0000.EXT … STEM-(frames − 1).EXT for an
// image sequence (frames asked for, or a preset that only moves: 24 frames, run_job's default).
struct FigureFiles {
  std::string stem, extension;
  int frames = 0;  // 0: one still
};

FigureFiles files_of(const pipeline::FigureRequest& f) {
  const figures::FigurePreset* p = figures::find_figure_preset(f.preset);
  const bool sequence = f.frames > 0 || (p && !p->still && p->moves);
  return {f.name, raytrace::figure_extension(f.format), sequence ? (f.frames > 0 ? f.frames : 24) : 0};
}

// Whether a still named `still` is one of the frames of `seq`: "motion-0003" of "motion".
bool is_frame_of(const std::string& still, const FigureFiles& seq) {
  const std::size_t n = seq.stem.size();
  if (still.size() != n + 5 || still.compare(0, n, seq.stem) != 0 || still[n] != '-') return false;
  int k = 0;
  for (std::size_t i = n + 1; i < still.size(); ++i) {
    if (still[i] < '0' || still[i] > '9') return false;
    k = 10 * k + (still[i] - '0');
  }
  return k < seq.frames;
}

bool same_file(const FigureFiles& a, const FigureFiles& b) {
  if (a.extension != b.extension) return false;
  if ((a.frames > 0) == (b.frames > 0)) return a.stem == b.stem;
  return a.frames > 0 ? is_frame_of(b.stem, a) : is_frame_of(a.stem, b);
}

// Two figures that would write one file (and list it twice in the manifest) are refused at the
// later one's name.
void require_distinct_files(const std::vector<pipeline::FigureRequest>& figures, const json& specs) {
  for (std::size_t i = 1; i < figures.size(); ++i)
    for (std::size_t k = 0; k < i; ++k) {
      if (!same_file(files_of(figures[i]), files_of(figures[k]))) continue;
      const std::string given = specs[i].contains("name") ? "\"" + figures[i].name + "\"" : "the default name \"" + figures[i].name + "\"";
      throw InputError(child_path(index_path("figures", i), "name"),
                       given + " writes a file of " + index_path("figures", k) + " (\"" + figures[k].name +
                           "\"); give each figure a name of its own");
    }
}

// The formats the spec names (or the default four), as the export module knows them.
std::vector<export_::MeshFormat> formats_of(const json& j) {
  const std::vector<std::string> names = j.contains("formats") ? list_of(j["formats"], "formats", kFormats)
                                                               : std::vector<std::string>{"stl", "3mf", "glb", "obj"};
  std::vector<export_::MeshFormat> out;
  for (const std::string& n : names) out.push_back(*export_::parse_format(n));
  return out;
}

// The options of the model, with their defaults (docs/spec.md).
pipeline::ModelOptions model_options(const json& j, const std::string& task_kind) {
  pipeline::ModelOptions o;
  if (j.contains("description")) {
    if (!j["description"].is_string()) throw InputError("description", "expected a string");
    o.description = j["description"].get<std::string>();
  }
  if (j.contains("solids")) {
    for (const std::string& s : list_of(j["solids"], "solids", kSolids)) o.solids.push_back(*pipeline::parse_solid(s));
  } else {
    o.solids = pipeline::find_task_kind(task_kind)->default_solids;
  }
  if (j.contains("scale_mm")) o.scale_mm = positive(j["scale_mm"], "scale_mm");
  if (j.contains("thickness_mm")) o.thickness_mm = positive(j["thickness_mm"], "thickness_mm");
  if (j.contains("clearance_mm")) o.clearance_mm = positive(j["clearance_mm"], "clearance_mm");
  if (j.contains("axial_clearance_mm")) o.axial_clearance_mm = positive(j["axial_clearance_mm"], "axial_clearance_mm");
  if (j.contains("chordal_error_mm")) o.chordal_error_mm = positive(j["chordal_error_mm"], "chordal_error_mm");
  if (j.contains("assembly_angle_deg")) o.assembly_angle_deg = read_number(j["assembly_angle_deg"], "assembly_angle_deg");
  if (j.contains("kit_screw")) {
    if (!j["kit_screw"].is_string()) throw InputError("kit_screw", "expected a string: M2.5, M3, M4 or M5");
    o.kit_screw = j["kit_screw"].get<std::string>();
  }
  if (j.contains("kit_allow_support")) {
    if (!j["kit_allow_support"].is_boolean()) throw InputError("kit_allow_support", "expected true or false");
    o.kit_allow_support = j["kit_allow_support"].get<bool>();
  }
  if (j.contains("mjcf_density_g_cm3")) o.mjcf_density_g_cm3 = positive(j["mjcf_density_g_cm3"], "mjcf_density_g_cm3");
  if (j.contains("mjcf_damping_nms")) o.mjcf_damping_nms = non_negative(j["mjcf_damping_nms"], "mjcf_damping_nms");
  if (j.contains("mjcf_friction_nm")) o.mjcf_friction_nm = non_negative(j["mjcf_friction_nm"], "mjcf_friction_nm");
  return o;
}

}  // namespace

RunSpec parse_run_spec(const json& j) {
  check_keys(j, "", {"description", "task", "solids", "formats", "figures", "scale_mm", "thickness_mm",
                     "clearance_mm", "axial_clearance_mm", "chordal_error_mm", "assembly_angle_deg", "kit_screw",
                     "kit_allow_support", "mjcf_density_g_cm3", "mjcf_damping_nms", "mjcf_friction_nm"});
  RunSpec s;
  const json& task = require(j, "", "task");
  if (!task.is_object() || task.size() != 1) {
    std::string kinds;
    for (const std::string& k : kTaskKinds) kinds += (kinds.empty() ? "" : ", ") + k;
    throw InputError("task", "expected an object with exactly one of " + kinds);
  }
  s.task_kind = one_of(json(task.begin().key()), "task", kTaskKinds);
  pipeline::Job& job = s.job;
  job.model = model_options(j, s.task_kind);
  job.formats = formats_of(j);
  if (j.contains("figures")) {
    const json& figs = j["figures"];
    if (!figs.is_array()) throw InputError("figures", "expected an array of figure objects");
    for (std::size_t i = 0; i < figs.size(); ++i) job.figures.push_back(parse_figure(figs[i], index_path("figures", i), i));
    require_distinct_files(job.figures, figs);
    require_bounded_rendering(job.figures);
  }
  const std::string task_path = child_path("task", s.task_kind);
  job.task = read_task(s.task_kind, task.begin().value(), task_path);
  return s;
}

core::InputError at_spec_path(const core::InputError& e, const std::string& task_kind) {
  const std::string& f = e.field_path;
  if (f != "task" && f.rfind("task.", 0) != 0) return e;  // options and figures: named as in the spec
  const std::string kind_path = child_path("task", task_kind);
  if (f == "task") return core::InputError(kind_path, e.reason);
  // A member ("g1", "s13", "positions[1]") in the contract's words; those that are the kind's key
  // themselves ("positions[1]", "relative_screws[0]") sit right under "task".
  const std::string member = rerooted(core::InputError(f.substr(5), e.reason), "", "").field_path;
  return core::InputError(child_path(member.rfind(task_kind, 0) == 0 ? "task" : kind_path, member), e.reason);
}

}  // namespace screwmesh::spec
