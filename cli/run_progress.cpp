#include "run_progress.h"

#include <algorithm>
#include <string>

namespace screwmesh::cli {

RunProgress::RunProgress(std::size_t jobs, bool enabled)
    : done_(jobs), bar_("run", enabled, [this] {
        return Progress{fraction(), std::to_string(finished()) + "/" + std::to_string(done_.size()) + " jobs"};
      }) {
  for (auto& d : done_) d.store(0.0);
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
  bar_.tick();
}

}  // namespace screwmesh::cli
