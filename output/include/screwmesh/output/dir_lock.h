#pragma once
// DirLock: one run at a time on an output folder. An exclusive flock(2) on DIR/.screwmesh-lock,
// held from before DIR is read until the run has committed or undone everything; a second run
// on the same DIR is refused (exit 2) rather than made to wait behind a run that may take hours.
#include <filesystem>

namespace screwmesh::output {

// The lock file's name inside DIR (the only entry of its own a run leaves in DIR while it works).
inline constexpr const char* kLockName = ".screwmesh-lock";

class DirLock {
 public:
  // Locks dir, which must exist. Throws core::InputError naming dir when another run holds the
  // lock (with its process id) or the lock file cannot be made (a read-only DIR); throws
  // std::system_error with ENOENT when dir vanished under it (a failed run removing the DIR it made).
  explicit DirLock(const std::filesystem::path& dir);
  // Removes the lock file, then releases the lock (a run that opened the removed file sees that
  // its path is gone and starts over, so two runs never both believe they hold it).
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace screwmesh::output
