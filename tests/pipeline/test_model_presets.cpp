// The figure presets' registry (figures/figure_presets.h) as the pipeline makes it: the model of
// a task of each kind has exactly the registry's presets of its geometry, stills as scenes and
// moving ones as motions, and the presets that draw the links draw them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "screwmesh/figures/figure_presets.h"
#include "screwmesh/geom/line.h"
#include "screwmesh/pipeline/build_model.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::pipeline {
namespace {

using figures::figure_presets;
using figures::find_figure_preset;
using figures::FigurePreset;
using figures::PresetSource;

const double kHalfRoot3 = std::sqrt(3.0) / 2.0;

// Perez Gracia §5.3.2, as samples/run_perez_gracia_example2.json gives it: S12, S13.
RelativeScrewsTask example2() {
  const auto screw = [](const geom::Vec3& direction, const geom::Vec3& point, double angle_deg, double t) {
    return geom::FiniteScrew::from_axis(geom::Line::from_point_direction(point, direction), angle_deg * M_PI / 180.0, t);
  };
  return {screw({1, 0, 0}, {0, 0, 0}, 30, 0.5), screw({0.5, kHalfRoot3, 0}, {0, 0, 2.5}, 90, 0.2)};
}

// A task of one kind and the geometry its presets are drawn from, in figures' words.
struct Sample {
  std::string kind;
  Task task;
  PresetSource source;
};

// A task of every kind: the run samples' (samples/run_*.json), positions from example 2's screws.
std::vector<Sample> samples() {
  const RelativeScrewsTask r = example2();
  const geom::RigidTransform p1 = geom::RigidTransform::identity();
  const PositionsTask positions{{p1, r.s12.to_transform() * p1, r.s13.to_transform() * p1}};
  const double c = kHalfRoot3;
  const LineDisplacementTask ramahi_tokad_example1{{0, c, 0.5}, {8, 2 * c, 1}, {0, -c, 0.5}, {-8, -4 * c, 2}};
  const ScrewsTask two_screws{{geom::Screw::from_point_direction({0, 0, 0}, {1, 0, 0}, 0.2),
                               geom::Screw::from_point_direction({0, 0, 1}, {0.5, c, 0}, -0.3)}};
  return {{"relative_screws", r, PresetSource::bennett_linkage},
          {"positions", positions, PresetSource::bennett_linkage},
          {"line_displacement", ramahi_tokad_example1, PresetSource::finite_screw_cylindroid},
          {"screws", two_screws, PresetSource::two_screw_cylindroid}};
}

// No solids, coarse surfaces: only the scenes are looked at.
ModelOptions scenes_only(bool links_shown) {
  ModelOptions o;
  o.chordal_error_mm = 0.5;
  o.links_shown = links_shown;
  return o;
}

bool draws_links(const raytrace::Figure& f) {
  for (const core::Part& p : f.parts)
    if (p.name.starts_with("link-")) return true;
  return false;
}

TEST(ModelPresets, EachTaskKindHasExactlyTheRegistrysPresetsOfItsGeometry) {
  for (const Sample& s : samples()) {
    const Model m = build_model(s.task, scenes_only(false));
    ASSERT_EQ(m.report.task_kind, s.kind);
    for (const FigurePreset& p : figure_presets()) {
      const bool made = p.of(s.source) && !p.job_parts;  // "parts" is the job's, from the solids
      EXPECT_EQ(m.scenes.count(p.name), made && p.still ? 1u : 0u) << s.kind << ": " << p.name;
      EXPECT_EQ(m.motions.count(p.name), made && p.moves ? 1u : 0u) << s.kind << ": " << p.name;
    }
    for (const auto& [name, scene] : m.scenes) EXPECT_NE(find_figure_preset(name), nullptr) << name;
    for (const auto& [name, motion] : m.motions) EXPECT_NE(find_figure_preset(name), nullptr) << name;
  }
}

TEST(ModelPresets, TheLinkPresetsDrawTheLinksAndNoOtherDoes) {
  const Model m = build_model(example2(), scenes_only(true));
  for (const FigurePreset& p : figure_presets()) {
    if (!p.of(PresetSource::bennett_linkage) || p.job_parts) continue;
    if (p.still) {
      EXPECT_EQ(draws_links(m.scenes.at(p.name)), p.shows_links) << p.name;
    }
    if (p.moves) {
      EXPECT_EQ(draws_links(m.motions.at(p.name)(0.5)), p.shows_links) << p.name;
    }
  }
}

TEST(ModelPresets, TheJobMakesTheLinksForTheRegistrysLinkPresets) {
  for (const FigurePreset& p : figure_presets()) EXPECT_EQ(preset_shows_links(p.name), p.shows_links) << p.name;
  EXPECT_FALSE(preset_shows_links("perez-gracia-fig3.3"));
}

}  // namespace
}  // namespace screwmesh::pipeline
