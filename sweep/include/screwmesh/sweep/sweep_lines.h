#pragma once
// The lines of a design sweep's files (docs/sweeps.md): a task line of TASKS.jsonl read and
// turned into its result line of RESULTS.jsonl, and the lines of a seeded random task file. A
// result line's bytes depend on the task line and the sweep's options alone (no clock unless
// asked), so that shards merged are the bytes of one run.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "screwmesh/pipeline/sweep.h"

namespace screwmesh::sweep {

// What a sweep does to each of its lines.
struct SweepRun {
  pipeline::SweepWhat what = pipeline::SweepWhat::synth;
  pipeline::SweepShard shard;
  bool timed = false;  // add "seconds", the task's wall time (then the bytes differ run to run)
};

// The key that places a task line in a shard: its "id" when the line is an object with a string
// id, otherwise "line N" (so that a line too bad to have an id still lands in exactly one shard).
std::string sweep_shard_key(std::string_view text, std::uint64_t line);

// The id of a task line, or "" when it has none that can be read.
std::string sweep_task_id(std::string_view text);

// The result line (no newline) of task line `text`, the file's line number `line` (from 1):
// {"line", "id", "what", "error", "angles_deg", "bennett", "relative_residual", "full_turn",
// "min_clearance_mm", "free_deg", "why_not_full_turn", "print"[, "seconds"]}; a bad line is a
// result whose "error" names the field ("positions[1]: …"). nullopt for a blank line or a line
// of another shard. Never throws for what a line holds.
std::optional<std::string> sweep_result_line(std::string_view text, std::uint64_t line, const SweepRun& run);

// The result line of task line `line` refused whole for `reason` (a line too long to read), in
// the shard of "line N"; nullopt for another shard's.
std::optional<std::string> sweep_refused_line(std::uint64_t line, const SweepRun& run, const std::string& reason);

// Line `index` (from 0) of the random task file of seed: {"id": "s<seed>-<index>",
// "relative_screws": [S12, S13]} (pipeline::random_sweep_task).
std::string random_task_line(std::uint64_t seed, std::uint64_t index);

}  // namespace screwmesh::sweep
