#pragma once
// RunProgress: the progress bar (ProgressBar) of `screwmesh run` and its batches
// (issue 8). Jobs report the fraction of their own steps done; the bar shows the mean and the
// count of finished jobs.
#include <atomic>
#include <cstddef>
#include <vector>

#include "progress_bar.h"

namespace screwmesh::cli {

class RunProgress {
 public:
  // `jobs` jobs; `enabled` false (or stderr not a terminal) keeps it silent.
  RunProgress(std::size_t jobs, bool enabled);

  // Job `job` has done `fraction` (0…1) of its steps; any thread.
  void report(std::size_t job, double fraction);

  // The mean fraction over the jobs, and how many are complete.
  double fraction() const;
  std::size_t finished() const;

 private:
  std::vector<std::atomic<double>> done_;
  ProgressBar bar_;  // after done_: its last line, drawn when it goes, reads done_
};

}  // namespace screwmesh::cli
