#pragma once
// Internal: a progress bar on stderr for long renders — only when stderr is a terminal and only
// once the work has taken more than a second, so that scripts and quick renders stay quiet.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>

namespace screwmesh::raytrace {

class ProgressBar {
 public:
  ProgressBar(std::size_t total, bool wanted);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // One more unit done; any thread.
  void advance();

 private:
  void draw(std::size_t done);

  std::size_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace screwmesh::raytrace
