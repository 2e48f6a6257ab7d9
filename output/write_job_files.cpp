// write_job_files: model → mesh files and figures, side by side.
#include <atomic>
#include <cmath>
#include <sstream>

#include <tbb/parallel_for.h>

#include "screwmesh/core/error.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/export/write_mjcf.h"
#include "screwmesh/export/write_motion_glb.h"
#include "screwmesh/export/write_part_files.h"
#include "screwmesh/figures/figure_presets.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/output/write_job_files.h"
#include "screwmesh/pipeline/job.h"
#include "screwmesh/raytrace/figure.h"
#include "screwmesh/pipeline/side_by_side.h"
#include "step_files.h"

namespace screwmesh::output {

namespace fs = std::filesystem;

namespace {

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
void require_valid(const pipeline::Model& model) {
  std::vector<const core::Part*> all;
  for (const auto* list : {&model.parts, &model.assembly})
    for (const core::Part& p : *list) all.push_back(&p);
  if (model.mjcf)
    for (const export_::MjcfLink& l : model.mjcf->links) all.push_back(&l.part);
  std::vector<std::string> why(all.size());
  tbb::parallel_for(std::size_t(0), all.size(), [&](std::size_t i) { why[i] = invalidity(*all[i]); });
  for (const std::string& w : why)
    if (!w.empty()) throw core::InvalidMeshError(w);
}

// motion.glb's pace: the input joint turns 60° a second, a full turn in 6 s.
constexpr double kMotionDegreesPerSecond = 60.0;

// DIR/motion.glb: the links through the motion's keys, key 0 at time 0 (docs/cli.md). Its links
// need no check of their own: the collision sweep that found the keys' range counts a link that
// is not a valid solid as colliding everywhere, so a motion exists only for valid links.
MeshOutput motion_stage(const pipeline::LinkageMotion& motion, const fs::path& root, core::AtomicOutput& out) {
  export_::PartsMotion keys;
  for (std::size_t k = 0; k < motion.theta_deg.size(); ++k) {
    keys.times_s.push_back((motion.theta_deg[k] - motion.theta_deg.front()) / kMotionDegreesPerSecond);
    keys.poses.emplace_back(motion.poses[k].begin(), motion.poses[k].end());
  }
  const fs::path path = root / "motion.glb";
  return {fs::relative(path, root), "motion", export_::MeshFormat::glb,
          export_::write_motion_glb(motion.links, keys, "cycle", path, out), ""};
}

// DIR/mujoco/linkage.xml and its meshes: the meshes as parts mjcf-link-1 …, the model as part
// "mjcf" of format "mjcf" with the triangles of the meshes it names.
std::vector<MeshOutput> mjcf_stage(const export_::MjcfLinkage& model, const fs::path& root, core::AtomicOutput& out) {
  const fs::path dir = root / "mujoco";
  fs::create_directories(dir);
  const export_::MjcfFiles files = export_::write_mjcf(model, dir, out);
  std::vector<MeshOutput> rows;
  std::size_t triangles = 0;
  for (const export_::WrittenFile& w : files.meshes) {
    rows.push_back({fs::relative(w.path, root), "mjcf-" + w.part, w.format, w.triangles, ""});
    triangles += w.triangles;
  }
  rows.push_back({fs::relative(files.xml, root), "mjcf", export_::MeshFormat::stl_binary, triangles, "mjcf"});
  return rows;
}

// Every solid checked, then written in every format, and the linkage's motion.
std::vector<MeshOutput> export_stage(const pipeline::Job& job, const pipeline::Model& model, const fs::path& root) {
  require_valid(model);
  core::AtomicOutput out;
  std::vector<MeshOutput> rows;
  std::vector<export_::MeshFormat> meshes = job.formats;  // step is written from the exact solids
  std::erase(meshes, export_::MeshFormat::step);
  for (const auto& w : export_::write_part_files(model.parts, root, meshes, out))
    rows.push_back({fs::relative(w.path, root), w.part, w.format, w.triangles, ""});
  if (!model.assembly.empty()) {
    for (const export_::MeshFormat f : meshes) {
      const fs::path path = root / export_::file_name("assembly", f);
      rows.push_back({fs::relative(path, root), "assembly", f, export_::write_mesh(model.assembly, path, f, out), ""});
    }
  }
  if (meshes.size() < job.formats.size())
    for (MeshOutput& r : step_stage(model, root, out)) rows.push_back(std::move(r));
  if (model.motion) rows.push_back(motion_stage(*model.motion, root, out));
  if (model.mjcf)
    for (MeshOutput& r : mjcf_stage(*model.mjcf, root, out)) rows.push_back(std::move(r));
  out.commit();
  return rows;
}

// Refuses a preset the model has neither as a scene nor as a motion, listing those it has.
[[noreturn]] void refuse_preset(const pipeline::FigureRequest& f, const pipeline::Model& model, const std::string& field) {
  std::string known = figures::presets::parts;
  for (const auto& [name, scene] : model.scenes) known += ", " + name;
  for (const auto& [name, motion] : model.motions)
    if (!model.scenes.count(name)) known += ", " + name;
  throw core::InputError(field + ".preset", "\"" + f.preset + "\" is not one of " + known);
}

// The scene a preset shows: one the geometry stage made, or "parts" (every solid).
raytrace::Figure scene_for(const pipeline::FigureRequest& f, const pipeline::Model& model, const std::string& field) {
  if (const auto it = model.scenes.find(f.preset); it != model.scenes.end()) return it->second;
  if (f.preset != figures::presets::parts) refuse_preset(f, model, field);
  raytrace::Figure fig;
  fig.parts = model.parts;
  fig.parts.insert(fig.parts.end(), model.assembly.begin(), model.assembly.end());
  return fig;
}

// The request's size and look on a preset's scene; its view unless the request names one.
raytrace::Figure styled(raytrace::Figure fig, const pipeline::FigureRequest& f) {
  if (f.view) fig.view = *f.view;
  fig.options.width = f.width;
  fig.options.height = f.height;
  fig.options.samples_per_pixel = f.samples;
  fig.options.background = f.transparent ? raytrace::Background::transparent : raytrace::Background::white;
  fig.text = f.text;
  fig.format = f.format;
  for (const auto& [part, opacity] : f.opacity) fig.opacity[part] = opacity;
  return fig;
}

// A motion's frames at equal steps of the input angle over one turn, from the build pose.
std::vector<raytrace::Figure> sequence_frames(const pipeline::FigureRequest& f, int frames,
                                              const std::function<raytrace::Figure(double)>& motion) {
  std::vector<raytrace::Figure> out;
  for (int k = 0; k < frames; ++k) out.push_back(styled(motion(2.0 * M_PI * k / frames), f));
  return out;
}

// A preset that only moves renders this many frames unless the request says.
constexpr int kDefaultFrames = 24;

// Each figure (a sequence counts as one) calls figure_done when its files are written.
std::vector<FigureOutput> figure_stage(const pipeline::Job& job, const pipeline::Model& model, const fs::path& root,
                                       const std::function<void()>& figure_done) {
  std::vector<FigureOutput> rows;
  const fs::path dir = root / "figures";
  const auto row = [&](const fs::path& path, const pipeline::FigureRequest& f) {
    rows.push_back({fs::relative(path, root), f.width, f.height});
  };
  if (!job.figures.empty()) fs::create_directories(dir);
  for (std::size_t i = 0; i < job.figures.size(); ++i) {
    const pipeline::FigureRequest& f = job.figures[i];
    const std::string field = core::element("figures", i);
    const bool still = model.scenes.count(f.preset) || f.preset == figures::presets::parts;
    const auto motion = model.motions.find(f.preset);
    if (still && f.frames == 0) {  // a still unless frames are asked for
      const fs::path path = dir / (f.name + raytrace::figure_extension(f.format));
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

}  // namespace

JobFiles write_job_files(const pipeline::Job& job, const fs::path& dir, const JobProgress& progress) {
  const double steps = 2.0 + double(job.figures.size());
  std::atomic<int> done{0};  // the export and figure stages step from two threads
  const auto step = [&] {
    const int d = ++done;
    if (progress) progress(d / steps);
  };
  JobFiles files{pipeline::build_job_model(job), {}, {}};
  step();
  // The files and the figures at once: each stage is parallel inside, and side by side they
  // keep both cores busy through each other's serial parts.
  pipeline::side_by_side(
      [&] {
        files.meshes = export_stage(job, files.model, dir);
        step();
      },
      [&] { files.figures = figure_stage(job, files.model, dir, step); });
  return files;
}

}  // namespace screwmesh::output
