#include "screwmesh/core/atomic_output.h"

#include <atomic>
#include <string>
#include <system_error>
#include <unistd.h>

namespace screwmesh::core {
namespace fs = std::filesystem;

AtomicOutput::~AtomicOutput() {
  if (!committed_) discard();
}

fs::path AtomicOutput::temporary_for(const fs::path& final_path) {
  const std::lock_guard lock(mutex_);
  for (const auto& [tmp, fin] : files_)
    if (fin == final_path) return tmp;
  static std::atomic<unsigned> counter{0};
  std::string name = ".";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + string
  name += final_path.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  fs::path tmp = final_path.parent_path() / name;
  files_.emplace_back(tmp, final_path);
  return tmp;
}

void AtomicOutput::commit() {
  for (std::size_t i = 0; i < files_.size(); ++i) {
    std::error_code ec;
    if (!fs::is_regular_file(files_[i].first, ec)) {
      discard();
      throw OutputError(files_[i].second.string() + ": nothing was written");
    }
    fs::rename(files_[i].first, files_[i].second, ec);
    if (ec) {
      const std::string why = files_[i].second.string() + ": " + ec.message();
      // Leave no half-replaced set: the files this commit put in place go, the temporaries too.
      for (std::size_t j = 0; j < i; ++j) fs::remove(files_[j].second, ec);
      files_.erase(files_.begin(), files_.begin() + std::ptrdiff_t(i));
      discard();
      throw OutputError(why);
    }
  }
  committed_ = true;
}

void AtomicOutput::discard() noexcept {
  for (const auto& entry : files_) {
    std::error_code ec;
    fs::remove(entry.first, ec);
  }
  files_.clear();
  committed_ = true;
}

}  // namespace screwmesh::core
