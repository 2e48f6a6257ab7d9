#pragma once
// ProgressBar: one line on stderr, "screwmesh: LABEL [####....]  NN%  DETAIL  T s", for work
// that may take long (`screwmesh run` and its batches, see RunProgress). Drawn only when stderr
// is a terminal and only once the work has taken more than a second, then at most every 100 ms,
// so that scripts and quick runs stay quiet.
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace screwmesh::cli {

// What a bar shows: the fraction done (0…1, clamped) and a short detail ("2/4 jobs") or "".
struct Progress {
  double fraction = 0.0;
  std::string detail;
};

class ProgressBar {
 public:
  // `state` is asked for what to draw whenever a line is due; `wanted` false keeps it silent.
  ProgressBar(std::string label, bool wanted, std::function<Progress()> state);
  // Draws the final state and ends the line, if a line was drawn.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Some work was done; draws when a line is due. Any thread: a caller that finds another one
  // drawing goes on without waiting.
  void tick();

 private:
  void draw();

  std::string label_;
  std::function<Progress()> state_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace screwmesh::cli
