#include "run_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace screwmesh::cli {

RunProgress::RunProgress(std::size_t jobs, bool enabled)
    : done_(jobs), enabled_(enabled && ::isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()),
      last_(start_) {
  for (auto& d : done_) d.store(0.0);
}

RunProgress::~RunProgress() {
  if (!drawn_) return;
  draw();
  std::fputc('\n', stderr);
}

double RunProgress::fraction() const {
  if (done_.empty()) return 1.0;
  double sum = 0.0;
  for (const auto& d : done_) sum += d.load();
  return sum / double(done_.size());
}

std::size_t RunProgress::finished() const {
  return std::size_t(std::count_if(done_.begin(), done_.end(), [](const auto& d) { return d.load() >= 1.0; }));
}

void RunProgress::report(std::size_t job, double fraction) {
  if (job < done_.size()) done_[job].store(std::clamp(fraction, 0.0, 1.0));
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock || (drawn_ && now - last_ < std::chrono::milliseconds(100))) return;
  last_ = now;
  draw();
}

void RunProgress::draw() {
  constexpr int kWidth = 40;
  const double f = fraction();
  const int filled = int(f * kWidth + 0.5);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = 0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\rscrewmesh: run [%s] %3d%%  %zu/%zu jobs  %5.1f s", bar, int(100 * f + 0.5), finished(),
               done_.size(), s);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace screwmesh::cli
