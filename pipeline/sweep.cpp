#include "screwmesh/pipeline/sweep.h"

#include <cmath>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/line.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::pipeline {

namespace {


// SplitMix64 (Steele, Lea and Flood 2014): a stream fixed by its seed on every platform, unlike
// the standard distributions, whose algorithms the library chooses.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi), rounded to 1e-6 so that the task file's text is short and exact.
  double uniform(double lo, double hi) {
    const double u = double(next() >> 11) * 0x1.0p-53;
    return std::round((lo + (hi - lo) * u) * 1e6) / 1e6;
  }
};

}  // namespace

std::string_view sweep_what_name(SweepWhat what) {
  switch (what) {
    case SweepWhat::synth: return "synth";
    case SweepWhat::design: return "design";
    case SweepWhat::print: return "print";
  }
  return "";
}

std::optional<SweepWhat> find_sweep_what(std::string_view name) {
  for (SweepWhat w : {SweepWhat::synth, SweepWhat::design, SweepWhat::print})
    if (sweep_what_name(w) == name) return w;
  return std::nullopt;
}

std::vector<Solid> sweep_solids(SweepWhat what) {
  if (what == SweepWhat::synth) return {};
  if (what == SweepWhat::design) return {Solid::assembly};
  return {Solid::assembly, Solid::print};
}

bool in_shard(std::string_view id, SweepShard s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a's offset basis and prime (64 bits)
  for (const char c : id) h = (h ^ std::uint64_t(static_cast<unsigned char>(c))) * 0x100000001b3ULL;
  return h % std::uint64_t(s.count) == std::uint64_t(s.index - 1);
}

SweepOutcome sweep_task(const Task& task, ModelOptions options, SweepWhat what) {
  options.solids = sweep_solids(what);
  SweepOutcome out;
  try {
    Model m = build_model(task, options);
    out.synthesis = *m.report.synthesis;
    out.assembly = std::move(m.report.assembly);
    out.print = std::move(m.report.print);
  } catch (const core::InvalidMeshError& e) {
    // No design of the links is free at any angle: the task has a linkage, not a print.
    options.solids.clear();
    out.synthesis = *build_model(task, options).report.synthesis;
    out.design_refusal = e.what();
  } catch (const core::InputError& e) {
    if (e.field_path != "solids" || what != SweepWhat::print) throw;
    // The print stage found the links colliding at every pose it tried: a refused print.
    SweepOutcome designed = sweep_task(task, options, SweepWhat::design);
    designed.print = PrintReport{{}, e.reason};
    return designed;
  }
  return out;
}

RandomSweepTask random_sweep_task(std::uint64_t seed, std::uint64_t index) {
  // Each task its own stream, so that task i is the same whatever the count asked for.
  SplitMix64 seeds{seed};
  SplitMix64 r{seeds.next() ^ (index * 0xd1b54a32d192ed03ULL)};
  r.next();
  RandomSweepTask t;
  t.angle12_deg = r.uniform(20.0, 160.0);
  const double slide12 = r.uniform(0.2, 1.0);
  t.angle13_deg = r.uniform(20.0, 160.0);
  const double slide13 = r.uniform(0.2, 1.0);
  const double tilt = r.uniform(20.0, 70.0) * core::kRadiansPerDegree, azimuth = r.uniform(0.0, 360.0) * core::kRadiansPerDegree;
  const double distance = r.uniform(0.2, 1.5), bearing = r.uniform(0.0, 360.0) * core::kRadiansPerDegree;
  const geom::Vec3 direction{std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt)};
  const geom::Vec3 point{distance * std::cos(bearing), distance * std::sin(bearing), 0.0};
  t.task.s12 = geom::FiniteScrew::from_axis(geom::Line::from_point_direction(geom::Vec3::Zero(), geom::Vec3::UnitZ()),
                                            t.angle12_deg * core::kRadiansPerDegree, slide12);
  t.task.s13 = geom::FiniteScrew::from_axis(geom::Line::from_point_direction(point, direction), t.angle13_deg * core::kRadiansPerDegree,
                                            slide13);
  return t;
}

}  // namespace screwmesh::pipeline
