#pragma once
// A design sweep's one task (docs/sweeps.md): which stage of the pipeline a sweep runs, the
// deterministic share of tasks a shard of a sweep takes, the outcome of one task, and the seeded
// random tasks of `screwmesh sweep --random`. No JSON here: screwmesh/sweep/sweep_lines.h reads and writes
// the lines of a sweep's files.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "screwmesh/pipeline/build_model.h"
#include "screwmesh/pipeline/model.h"
#include "screwmesh/pipeline/task.h"

namespace screwmesh::pipeline {

// How far a sweep takes each task: the synthesis only (milliseconds), the certified link design
// (full turn, least clearance; ~0.2 s), or that and the print-in-place layout's printability.
enum class SweepWhat { synth, design, print };

// "synth", "design", "print".
std::string_view sweep_what_name(SweepWhat what);
// The SweepWhat named name, or nullopt.
std::optional<SweepWhat> find_sweep_what(std::string_view name);
// The solids build_model is asked for at `what`: none; "assembly"; "assembly" and "print".
std::vector<Solid> sweep_solids(SweepWhat what);

// Shard K of N (1 ≤ K ≤ N) of a sweep.
struct SweepShard {
  int index = 1;
  int count = 1;
};

// Whether the task named id is shard s's: FNV-1a (64 bits) of the id's bytes, modulo N, is K − 1.
// Depends on the id alone, so every machine and every order of the file agrees.
bool in_shard(std::string_view id, SweepShard s);

// What a sweep learns of one task. synthesis always; assembly from `design` on, unless the
// search found no design free anywhere (then design_refusal says why); print at `print`.
struct SweepOutcome {
  geom::RRSynthesis synthesis;
  std::optional<AssemblyReport> assembly;
  std::optional<PrintReport> print;
  std::string design_refusal;
};

// The outcome of task at `what`, through build_model with sweep_solids(what) (options' own solids
// are replaced). Throws core::InputError as build_model does: a task of no linkage names "task".
SweepOutcome sweep_task(const Task& task, ModelOptions options, SweepWhat what);

// A seeded random three-position task (docs/sweeps.md, "Random tasks"): S12 about +Z through the
// origin; S13 about a direction at 20°-70° from +Z (any azimuth) through a point at distance
// 0.2-1.5 from the origin in the plane z = 0 (any bearing); each angle uniform in 20°-160°, each
// translation uniform in 0.2-1.0 (input units). Task `index` of seed `seed` is the same on every
// machine (a SplitMix64 stream of its own, values rounded to 1e-6).
struct RandomSweepTask {
  RelativeScrewsTask task;
  double angle12_deg = 0.0, angle13_deg = 0.0;  // the rotation angles drawn, degrees
};
RandomSweepTask random_sweep_task(std::uint64_t seed, std::uint64_t index);

}  // namespace screwmesh::pipeline
