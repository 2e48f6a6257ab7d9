#include "job.h"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <functional>
#include <sstream>

#include <tbb/parallel_for.h>

#include "model.h"
#include "screwmesh/export/mesh_format.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/export/write_part_files.h"
#include "screwmesh/core/input_error.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/raytrace/figure.h"
#include "side_by_side.h"
#include "screwmesh/core/part.h"

namespace screwmesh::cli {

namespace fs = std::filesystem;

namespace {

// A solid the tool made fails the validity check: an error (exit 3), never a warning.
struct InvalidMeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Why the part is not a valid solid, or "" when it is.
std::string invalidity(const core::Part& part) {
  const mesh::MeshValidity v = mesh::check_mesh(part.mesh);
  if (v.closed && v.manifold && v.outward && !v.self_intersecting && v.volume > 0.0 && v.degenerate_faces == 0)
    return "";
  std::ostringstream why;
  why << "part " << part.name << ": invalid mesh (closed " << v.closed << ", manifold " << v.manifold
      << ", outward " << v.outward << ", self-intersecting " << v.self_intersecting << ", volume "
      << v.volume << ")";
  return why.str();
}

// Checks every part (in parallel) and refuses the first invalid one in the model's order, so
// that the message does not depend on which thread finished first.
void require_valid(const Model& model) {
  std::vector<const core::Part*> all;
  for (const auto* list : {&model.parts, &model.assembly})
    for (const core::Part& p : *list) all.push_back(&p);
  std::vector<std::string> why(all.size());
  tbb::parallel_for(std::size_t(0), all.size(), [&](std::size_t i) { why[i] = invalidity(*all[i]); });
  for (const std::string& w : why)
    if (!w.empty()) throw InvalidMeshError(w);
}

std::vector<export_::MeshFormat> formats_of(const RunSpec& spec) {
  std::vector<export_::MeshFormat> out;
  for (const std::string& f : spec.formats) out.push_back(*export_::parse_format(f));
  return out;
}

json output_row(const fs::path& root, const fs::path& path, const std::string& part,
                export_::MeshFormat f, std::size_t triangles) {
  return {{"path", fs::relative(path, root).string()}, {"part", part},
          {"format", std::string(export_::format_name(f))}, {"triangles", triangles}, {"valid", true}};
}

// Every solid checked, then written in every format; rows for the manifest.
json export_stage(const RunSpec& spec, const Model& model, const fs::path& root) {
  require_valid(model);
  const auto formats = formats_of(spec);
  export_::AtomicOutput out;
  json rows = json::array();
  for (const auto& w : export_::write_part_files(model.parts, root, formats, "", out))
    rows.push_back(output_row(root, w.path, w.part, w.format, w.triangles));
  if (!model.assembly.empty()) {
    for (const export_::MeshFormat f : formats) {
      const fs::path path = root / export_::file_name("assembly", f);
      rows.push_back(output_row(root, path, "assembly", f, export_::write_mesh(model.assembly, path, f, out)));
    }
  }
  out.commit();
  return rows;
}

// Refuses a preset the model has neither as a scene nor as a motion, listing those it has.
[[noreturn]] void refuse_preset(const FigureSpec& f, const Model& model, const std::string& field) {
  std::string known = "parts";
  for (const auto& [name, scene] : model.scenes) known += ", " + name;
  for (const auto& [name, motion] : model.motions)
    if (!model.scenes.count(name)) known += ", " + name;
  throw core::InputError(field + ".preset", "\"" + f.preset + "\" is not one of " + known);
}

// The scene a preset shows: one the geometry stage made, or "parts" (every solid).
raytrace::Figure scene_for(const FigureSpec& f, const Model& model, const std::string& field) {
  if (const auto it = model.scenes.find(f.preset); it != model.scenes.end()) return it->second;
  if (f.preset != "parts") refuse_preset(f, model, field);
  raytrace::Figure fig;
  fig.parts = model.parts;
  fig.parts.insert(fig.parts.end(), model.assembly.begin(), model.assembly.end());
  return fig;
}

// The spec's size and look on a preset's scene; its view unless the spec names one.
raytrace::Figure styled(raytrace::Figure fig, const FigureSpec& f) {
  if (!f.view.empty()) fig.view = raytrace::View::named(f.view);
  fig.options.width = f.width;
  fig.options.height = f.height;
  fig.options.samples_per_pixel = f.samples;
  fig.options.background = f.transparent ? raytrace::Background::transparent : raytrace::Background::white;
  return fig;
}

// A motion's frames at equal steps of the input angle over one turn, from the build pose.
std::vector<raytrace::Figure> sequence_frames(const FigureSpec& f, int frames,
                                              const std::function<raytrace::Figure(double)>& motion) {
  std::vector<raytrace::Figure> out;
  for (int k = 0; k < frames; ++k) out.push_back(styled(motion(2.0 * M_PI * k / frames), f));
  return out;
}

// A preset that only moves renders this many frames unless the spec says.
constexpr int kDefaultFrames = 24;

// Each figure (a sequence counts as one) calls figure_done when its files are written.
json figure_stage(const RunSpec& spec, const Model& model, const fs::path& root,
                  const std::function<void()>& figure_done) {
  json rows = json::array();
  const fs::path dir = root / "figures";
  const auto row = [&](const fs::path& path, const FigureSpec& f) {
    rows.push_back({{"path", fs::relative(path, root).string()}, {"width", f.width}, {"height", f.height}});
  };
  if (!spec.figures.empty()) fs::create_directories(dir);
  for (std::size_t i = 0; i < spec.figures.size(); ++i) {
    const FigureSpec& f = spec.figures[i];
    const std::string field = index_path("figures", i);
    const bool still = model.scenes.count(f.preset) || f.preset == "parts";
    const auto motion = model.motions.find(f.preset);
    if (still && f.frames == 0) {  // a still unless frames are asked for
      const fs::path path = dir / (f.name + ".png");
      raytrace::write_figure(styled(scene_for(f, model, field), f), path);
      row(path, f);
    } else if (motion != model.motions.end()) {  // a preset that only moves is a sequence anyway
      const int frames = f.frames > 0 ? f.frames : kDefaultFrames;
      for (const fs::path& path : raytrace::write_sequence(sequence_frames(f, frames, motion->second), dir, f.name))
        row(path, f);
    } else if (still) {
      throw core::InputError(field + ".frames", "preset \"" + f.preset + "\" does not move");
    } else {
      refuse_preset(f, model, field);
    }
    figure_done();
  }
  return rows;
}

// Writes text to path; every byte written, flushed and closed before it counts (a full disk or
// the file size limit is an error naming the file).
void write_text(const fs::path& path, const std::string& text) {
  std::unique_ptr<std::FILE, decltype(&std::fclose)> out(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!out || std::fwrite(text.data(), 1, text.size(), out.get()) != text.size() || std::fflush(out.get()) != 0)
    throw std::runtime_error(path.string() + ": " + std::strerror(errno));
  if (std::fclose(out.release()) != 0) throw std::runtime_error(path.string() + ": " + std::strerror(errno));
}

// spec → model → files, all staged; the manifest lists what was written (CONTRACT.md).
JobOutcome run_stages(const std::string& spec_path, const fs::path& out_dir, const JobProgress& progress) {
  JobOutcome o{spec_path, out_dir, 0, "", 0, 0};
  const RunSpec spec = parse_run_spec(read_json_input(spec_path));
  const double steps = 2.0 + double(spec.figures.size());
  std::atomic<int> done{0};  // the export and figure stages step from two threads
  const auto step = [&] {
    const int d = ++done;
    if (progress) progress(d / steps);
  };
  const Model model = build_model(spec);
  step();
  fs::create_directories(out_dir);
  // The files and the figures at once: each stage is parallel inside, and side by side they
  // keep both cores busy through each other's serial parts.
  json outputs, figures;
  side_by_side(
      [&] {
        outputs = export_stage(spec, model, out_dir);
        step();
      },
      [&] { figures = figure_stage(spec, model, out_dir, step); });
  const json manifest = {{"outputs", std::move(outputs)}, {"figures", std::move(figures)}};
  write_text(out_dir / "report.json", dumped(model.report) + "\n");
  write_text(out_dir / "manifest.json", dumped(manifest) + "\n");
  o.outputs = manifest["outputs"].size();
  o.figures = manifest["figures"].size();
  return o;
}

}  // namespace

JobOutcome run_job(const std::string& spec_path, const fs::path& out_dir, const JobProgress& progress) {
  JobOutcome o;
  try {
    o = run_stages(spec_path, out_dir, progress);
  } catch (const core::InputError& e) {
    o = {spec_path, out_dir, 2, e.what(), 0, 0};
  } catch (const InvalidMeshError& e) {
    o = {spec_path, out_dir, 3, e.what(), 0, 0};
  } catch (const std::exception& e) {
    o = {spec_path, out_dir, 1, e.what(), 0, 0};
  }
  if (progress) progress(1.0);
  return o;
}

}  // namespace screwmesh::cli
