#pragma once
// Job: one spec's work as typed values — its task, the model options, the export formats and the
// figures — and the model it asks for (output::write_job_files writes its files).
#include <cstddef>
#include <map>
#include <optional>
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

// Refuses a job with format step and a solid that has no exact B-rep (the cylindroid's, and
// those not built yet): core::InputError("formats", …) naming the solid and why, before any work.
void refuse_inexact_solids(const Job& job);

// The job's model: its options with the links made when a figure shows them, then build_model.
// Throws as build_model, after refuse_inexact_solids.
Model build_job_model(const Job& job);

// Whether the preset draws the links (its shows_links in figures' registry, figure_presets.h):
// then the links are made even when no link solid is asked for.
bool preset_shows_links(const std::string& preset);

}  // namespace screwmesh::pipeline
