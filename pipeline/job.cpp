#include "screwmesh/pipeline/job.h"

#include "screwmesh/figures/figure_presets.h"

namespace screwmesh::pipeline {

bool preset_shows_links(const std::string& preset) {
  const figures::FigurePreset* p = figures::find_figure_preset(preset);
  return p && p->shows_links;
}

Model build_job_model(const Job& job) {
  refuse_inexact_solids(job);
  ModelOptions options = job.model;
  for (const FigureRequest& f : job.figures) options.links_shown = options.links_shown || preset_shows_links(f.preset);
  return build_model(job.task, options);
}

}  // namespace screwmesh::pipeline
