#pragma once
// A screwmesh run as a child process the test can signal while it works, and the tree snapshots
// that tell whether an output folder is exactly as it was.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.h"

namespace screwmesh::test {

// A started `screwmesh ARGS...`, its stdout and stderr going to files beside `logs`.
struct RunProcess {
  pid_t pid = -1;
  std::filesystem::path out_log, err_log;

  // Starts screwmesh with args (no shell), stdin from /dev/null.
  RunProcess(const std::vector<std::string>& args, const std::filesystem::path& logs)
      : out_log(logs.string() + ".out"), err_log(logs.string() + ".err") {
    pid = ::fork();
    if (pid == 0) {
      const int in = ::open("/dev/null", O_RDONLY), out = ::open(out_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
                err = ::open(err_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(in, 0);
      ::dup2(out, 1);
      ::dup2(err, 2);
      std::vector<char*> argv{const_cast<char*>(SCREWMESH_EXE)};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(SCREWMESH_EXE, argv.data());
      ::_exit(127);
    }
  }
  // Waits for the end; the exit code (128 + signal when a signal killed it outright).
  int wait() {
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string err() const { return slurp(err_log); }
  // The worker process it forked (from /proc: its only child), polled for up to a minute (the
  // staging folder appears just before the fork); -1 when there is none.
  pid_t child() const {
    for (int i = 0; i < 6000; ++i) {
      const std::string kids = slurp("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
      if (!kids.empty()) return std::stoi(kids);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }
  ~RunProcess() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      wait();
    }
  }
};

// Entries of dir whose name starts with `prefix`.
inline std::vector<std::filesystem::path> entries_starting(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec); !ec && it != std::filesystem::directory_iterator(); ++it)
    if (it->path().filename().string().rfind(prefix, 0) == 0) out.push_back(it->path());
  return out;
}

// Polls (up to a minute) until `dir` holds a staging folder: the run has locked DIR and works.
inline bool wait_for_staging(const std::filesystem::path& dir) {
  for (int i = 0; i < 6000; ++i) {
    if (!entries_starting(dir, ".screwmesh-staging-").empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Everything under root, hidden entries included: path → bytes for files, "<dir>" for
// folders, "-> target" for symlinks.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> out;
  if (!fs::exists(fs::symlink_status(root))) return out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string rel = e.path().lexically_relative(root).string();
    if (e.is_symlink()) out[rel] = "-> " + fs::read_symlink(e.path()).string();
    else if (e.is_directory()) out[rel] = "<dir>";
    else out[rel] = slurp(e.path());
  }
  return out;
}

// Every run-owned hidden entry (".screwmesh-…") anywhere under root.
inline std::vector<std::string> hidden_leftovers(const std::filesystem::path& root) {
  std::vector<std::string> out;
  for (const auto& [rel, what] : snapshot(root))
    if (std::filesystem::path(rel).filename().string().rfind(".screwmesh-", 0) == 0) out.push_back(rel);
  return out;
}

}  // namespace screwmesh::test
