// ProgressBar: a line on stderr, redrawn in place (carriage return), only on a terminal and
// only once the work has lasted a second.
#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace screwmesh::cli {

ProgressBar::ProgressBar(std::string label, bool wanted, std::function<Progress()> state)
    : label_(std::move(label)), state_(std::move(state)), enabled_(wanted && ::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressBar::~ProgressBar() {
  if (!drawn_) return;
  draw();
  std::fputc('\n', stderr);
}

void ProgressBar::tick() {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock || (drawn_ && now - last_ < std::chrono::milliseconds(100))) return;
  last_ = now;
  draw();
}

void ProgressBar::draw() {
  constexpr int kWidth = 40;
  const Progress p = state_();
  const double f = std::clamp(p.fraction, 0.0, 1.0);
  const int filled = int(f * kWidth + 0.5);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = 0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string detail = p.detail.empty() ? "" : "  " + p.detail;
  std::fprintf(stderr, "\rscrewmesh: %s [%s] %3d%%%s  %5.1f s", label_.c_str(), bar, int(100 * f + 0.5),
               detail.c_str(), s);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace screwmesh::cli
