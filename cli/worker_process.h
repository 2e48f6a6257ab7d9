#pragma once
// The run's work in a child process, and the signals that interrupt it.
//
// Why a child: a signal handler cannot undo a run safely while the renderer's and the writers'
// threads go on creating files in the staging folder, and threads cannot be stopped from
// outside. A child process can: the parent (one thread, no handler at all) blocks SIGINT,
// SIGTERM, SIGHUP and SIGPIPE, waits on a signalfd for them next to the child's pipe, and on one
// kills the child with SIGKILL and reaps it — only then, with nothing left that could write,
// does it remove the staging folder and undo a commit. Every clean-up runs as ordinary code, so
// nothing needs to be async-signal-safe. The child dies with the parent (PR_SET_PDEATHSIG), so a
// SIGKILLed parent leaves no writer behind, only folders the next run removes (OutputFolder).
#include <signal.h>

#include <functional>
#include <string>

namespace screwmesh::cli {

class HeldSignals {
 public:
  // Blocks SIGINT, SIGTERM, SIGHUP and SIGPIPE in the calling thread (the process's only one:
  // run before any thread is started), so that they stay pending until taken. Ignores SIGXFSZ:
  // a write past the file size limit then fails with EFBIG, which the writer reports.
  HeldSignals();
  // Restores the signal mask.
  ~HeldSignals();
  HeldSignals(const HeldSignals&) = delete;
  HeldSignals& operator=(const HeldSignals&) = delete;

  // Takes one pending held signal; 0 when none is pending.
  int take() const;
  const sigset_t& set() const { return held_; }

 private:
  sigset_t held_, before_;
};

// How the worker ended.
struct WorkerEnd {
  std::string output;   // all it wrote to its pipe
  int signal = 0;       // the held signal that stopped the run (exit code 128 + signal), or 0
  std::string failure;  // why the child failed otherwise (a crash, a non-zero exit), or ""
};

// Runs work(fd) in a child process, which writes its result to fd and then exits 0; SIGINT,
// SIGTERM, SIGHUP have their default action there and SIGPIPE is ignored (a closed stderr
// fails a write, it does not kill the job). Returns once the child is reaped: after it ended,
// or after a held signal arrived and the child was killed.
WorkerEnd run_in_worker(const HeldSignals& held, const std::function<void(int fd)>& work);

// Writes all of text to fd; false on a failed write.
bool write_all(int fd, const std::string& text);

}  // namespace screwmesh::cli
