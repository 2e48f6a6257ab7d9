#pragma once
// RunProgress: one progress bar on stderr for `screwmesh run` and its batches — drawn only when
// stderr is a terminal and the run has taken more than a second, so that scripts and quick runs
// stay quiet (issue 8). Jobs report the fraction of their own steps done; the bar shows the mean.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <vector>

namespace screwmesh::cli {

class RunProgress {
 public:
  // `jobs` jobs; `enabled` false (or stderr not a terminal) keeps it silent.
  RunProgress(std::size_t jobs, bool enabled);
  ~RunProgress();
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;

  // Job `job` has done `fraction` (0…1) of its steps; any thread.
  void report(std::size_t job, double fraction);

  // The mean fraction over the jobs, and how many are complete.
  double fraction() const;
  std::size_t finished() const;

 private:
  void draw();

  std::vector<std::atomic<double>> done_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace screwmesh::cli
