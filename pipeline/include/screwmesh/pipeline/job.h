#pragma once
// Job: one spec's work as typed values — its task, the model options, the export formats and the
// figures — and run_job, which computes the model and writes every mesh file and figure of it.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "screwmesh/export/mesh_format.h"
#include "screwmesh/pipeline/build_model.h"
#include "screwmesh/raytrace/camera.h"
#include "screwmesh/raytrace/figure.h"

namespace screwmesh::pipeline {

// One figure to render (docs/spec.md "figures").
struct FigureRequest {
  std::string name;                 // output file stem, figures/NAME.png (.pdf, .svg)
  std::string preset;               // what to draw: a scene or motion of the model, or "parts"
  std::optional<raytrace::View> view;  // unset: the preset's own view
  int width = 1920, height = 1080;  // pixels
  int samples = 4;                  // samples per pixel
  bool transparent = false;         // RGBA with alpha 0 where nothing is
  int frames = 0;                   // > 0: an image sequence of the preset's motion, NAME-0000.png …
  raytrace::FigureFormat format = raytrace::FigureFormat::png;  // the file: NAME.png, .pdf or .svg
  raytrace::FigureText text;        // labels, legend, font size, dpi
  std::map<std::string, double> opacity;  // part name → opacity, over the preset's own
};

struct Job {
  Task task;
  ModelOptions model;
  std::vector<export_::MeshFormat> formats;
  std::vector<FigureRequest> figures;
};

// A file the job wrote, for the manifest (paths relative to the output folder).
struct MeshOutput {
  std::filesystem::path path;
  std::string part;
  export_::MeshFormat format;
  std::size_t triangles = 0;
  std::string format_label;  // when not empty, the manifest's format instead of format's name ("mjcf")
};
struct FigureOutput {
  std::filesystem::path path;
  int width = 0, height = 0;
};

struct JobFiles {
  Model model;
  std::vector<MeshOutput> meshes;
  std::vector<FigureOutput> figures;
};

// A solid the tool made fails the validity check: an error (exit 3), never a warning.
struct InvalidMeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The fraction (0…1) of a job's steps done — geometry, export, then each figure.
using JobProgress = std::function<void(double)>;

// Builds the model and writes its files into dir (which must exist): every solid checked, then
// written in every format, and every figure rendered. Throws core::InputError naming the argument
// (build_model's, or "figures[i].preset" / "figures[i].frames"), InvalidMeshError for a solid
// that fails the check, std::runtime_error for a file that cannot be written.
JobFiles run_job(const Job& job, const std::filesystem::path& dir, const JobProgress& progress = {});

// Whether the preset draws the links (its shows_links in figures' registry, figure_presets.h):
// then the links are made even when no link solid is asked for.
bool preset_shows_links(const std::string& preset);

}  // namespace screwmesh::pipeline
