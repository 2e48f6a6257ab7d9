#include "worker_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "screwmesh/core/error.h"

namespace screwmesh::cli {

HeldSignals::HeldSignals() {
  sigemptyset(&held_);
  for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&held_, s);
  ::signal(SIGXFSZ, SIG_IGN);
  ::sigprocmask(SIG_BLOCK, &held_, &before_);
}

HeldSignals::~HeldSignals() { ::sigprocmask(SIG_SETMASK, &before_, nullptr); }

int HeldSignals::take() const {
  const timespec now{0, 0};
  const int s = ::sigtimedwait(&held_, nullptr, &now);
  return s > 0 ? s : 0;
}

bool write_all(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += std::size_t(n);
  }
  return true;
}

namespace {

// The child: default actions for the held signals, death with the parent, the work, exit.
[[noreturn]] void be_worker(const HeldSignals& held, pid_t parent, int fd, const std::function<void(int)>& work) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl took hold
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
  ::signal(SIGPIPE, SIG_IGN);
  ::sigprocmask(SIG_UNBLOCK, &held.set(), nullptr);
  work(fd);
  ::close(fd);
  std::exit(0);  // flushes stdio; the parent's objects on the stack are not destroyed here
}

// Why a reaped child that wrote no result ended, in words.
std::string failure_of(int status) {
  if (WIFSIGNALED(status))
    return std::string("the run's worker process died of signal ") + std::to_string(WTERMSIG(status)) + " (" +
           ::strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "the run's worker process exited with code " + std::to_string(WEXITSTATUS(status));
  return "";
}

bool is_held(const HeldSignals& held, int s) { return sigismember(&held.set(), s) == 1; }

}  // namespace

WorkerEnd run_in_worker(const HeldSignals& held, const std::function<void(int fd)>& work) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw core::Error(core::ErrorKind::internal, std::string("pipe: ") + std::strerror(errno));
  const int signals = ::signalfd(-1, &held.set(), SFD_CLOEXEC);
  if (signals < 0) throw core::Error(core::ErrorKind::internal, std::string("signalfd: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) throw core::Error(core::ErrorKind::internal, std::string("fork: ") + std::strerror(errno));
  if (child == 0) {
    ::close(pipe_fds[0]);
    ::close(signals);
    be_worker(held, parent, pipe_fds[1], work);
  }
  ::close(pipe_fds[1]);
  WorkerEnd end;
  for (;;) {
    pollfd fds[2] = {{signals, POLLIN, 0}, {pipe_fds[0], POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0 && errno == EINTR) continue;
    if (fds[0].revents & POLLIN) {
      signalfd_siginfo info;
      if (::read(signals, &info, sizeof info) == ssize_t(sizeof info)) {
        end.signal = int(info.ssi_signo);
        ::kill(child, SIGKILL);
        break;
      }
    }
    if (fds[1].revents & (POLLIN | POLLHUP)) {
      char chunk[1 << 16];
      const ssize_t n = ::read(pipe_fds[0], chunk, sizeof chunk);
      if (n > 0) end.output.append(chunk, std::size_t(n));
      if (n == 0 || (n < 0 && errno != EINTR)) break;
    }
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  ::close(pipe_fds[0]);
  ::close(signals);
  if (end.signal == 0 && WIFSIGNALED(status) && is_held(held, WTERMSIG(status))) end.signal = WTERMSIG(status);
  else if (end.signal == 0) end.failure = failure_of(status);
  return end;
}

}  // namespace screwmesh::cli
