#include "screwmesh/output/dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "screwmesh/core/error.h"

namespace screwmesh::output {

namespace {

// The process id the holder wrote into the lock file, for the refusal's message.
std::string holder_of(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  return n > 0 ? " (process " + std::string(text, std::size_t(n)) + ")" : "";
}

// True when path still names the file open as fd (not removed or replaced since it was opened).
bool still_named(int fd, const std::filesystem::path& path) {
  struct stat open_file, named;
  return ::fstat(fd, &open_file) == 0 && ::lstat(path.c_str(), &named) == 0 &&
         open_file.st_dev == named.st_dev && open_file.st_ino == named.st_ino;
}

}  // namespace

DirLock::DirLock(const std::filesystem::path& dir) : path_(dir / kLockName) {
  const std::string field = "--out " + dir.string();
  // A handful of tries: each retry means the holder removed the file between our open and flock.
  for (int attempt = 0; attempt < 64; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0 && errno == ENOENT) throw std::system_error(errno, std::generic_category(), path_.string());
    if (fd < 0) throw core::InputError(field, std::string("cannot write here (") + std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      const std::string holder = holder_of(fd);
      ::close(fd);
      if (why == EWOULDBLOCK) throw core::InputError(field, "another screwmesh run is writing here" + holder);
      throw core::InputError(field, std::string("cannot lock ") + kLockName + " (" + std::strerror(why) + ")");
    }
    if (!still_named(fd, path_)) {
      ::close(fd);
      continue;
    }
    // Only informs a refused run's message, so a failed write here changes nothing else.
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
    }
    fd_ = fd;
    return;
  }
  throw core::InputError(field, "the lock file keeps changing under this run");
}

DirLock::~DirLock() {
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace screwmesh::output
