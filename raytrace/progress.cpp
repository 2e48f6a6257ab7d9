// The stderr progress bar.
#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace screwmesh::raytrace {

ProgressBar::ProgressBar(std::size_t total, bool wanted)
    : total_(total), enabled_(wanted && ::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressBar::~ProgressBar() {
  if (drawn_) {
    draw(total_);
    std::fputc('\n', stderr);
  }
}

void ProgressBar::advance() {
  const std::size_t done = ++done_;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock || (drawn_ && now - last_ < std::chrono::milliseconds(100))) return;
  last_ = now;
  draw(done);
}

void ProgressBar::draw(std::size_t done) {
  constexpr int kWidth = 40;
  const double f = total_ ? double(done) / double(total_) : 1.0;
  const int filled = int(f * kWidth + 0.5);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = 0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\rscrewmesh: rendering [%s] %3d%% %5.1f s", bar, int(100 * f + 0.5), s);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace screwmesh::raytrace
