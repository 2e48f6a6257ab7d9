#pragma once
// A sweep streamed through (docs/sweeps.md): TASKS read a line at a time, a batch of lines
// evaluated in parallel, their results appended to RESULTS in the file's order — memory bounded by
// the batch whatever the file's size — and a rerun resumed after the last complete result.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "screwmesh/sweep/sweep_lines.h"

namespace screwmesh::sweep {

// The longest task line read whole (bytes); a longer one is a result with its error.
inline constexpr std::size_t kMaxTaskLineBytes = std::size_t(1) << 20;

// One line of in (without its '\n'); false at the end. A line longer than max keeps its first
// max bytes, the rest skipped, and sets too_long.
bool read_bounded_line(std::istream& in, std::string& line, bool& too_long, std::size_t max = kMaxTaskLineBytes);

// Where a rerun resumes: after task line after_line, whose id (empty: none) the results hold.
struct SweepResume {
  std::uint64_t after_line = 0;  // 0: from the start
  std::string id;
};

// The resume point of the results file at path (absent or empty: the start). A torn last line,
// one a stopped run left without its newline, is cut off the file. Throws core::InputError
// ("--what") when the file holds results of another --what, ("RESULTS") when its last line is
// not a result.
SweepResume resume_point(const std::filesystem::path& path, const SweepRun& run);

struct SweepCounts {
  std::uint64_t lines = 0;    // task lines read (blank and skipped ones too)
  std::uint64_t results = 0;  // result lines written
  std::uint64_t errors = 0;   // of them, results with an error
};

// The results of the task lines of tasks after resume.after_line that are run.shard's, appended
// to results in the file's order, `batch` lines evaluated at a time (in parallel) and flushed.
// Throws core::InputError("TASKS") when line resume.after_line is not the task the results say.
SweepCounts run_sweep(std::istream& tasks, std::ostream& results, const SweepRun& run, const SweepResume& resume = {},
                      std::size_t batch = 64);

}  // namespace screwmesh::sweep
