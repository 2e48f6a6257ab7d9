#pragma once
// OutputFolder: the folder `screwmesh run` writes, kept to docs/cli.md, "The output folder".
//
// Construction makes DIR (and the parents it lacks), locks it (DirLock), finishes or undoes what
// a killed run left there, refuses DIR (core::InputError, exit 2) unless it is empty or holds an
// earlier run's output, and makes the run's staging folder inside DIR — the same file system, so
// that every later move is a rename(2) that cannot fail with EXDEV, whatever DIR is mounted on.
//
// commit() replaces the earlier output with what was staged, all or nothing:
//   1. mkdir DIR/.screwmesh-replaced-ID, move each entry being replaced into it;
//   2. rename the staging folder to DIR/.screwmesh-incoming-ID (this rename marks step 2);
//   3. move each staged entry into DIR;
//   4. ask keep_going() (a signal pending?) — the last point where everything is undone;
//   5. remove the incoming folder and the replaced output.
// A failure in 1-4 moves everything back in reverse order. A run killed outright (SIGKILL) leaves
// the hidden folders, and the next run on DIR puts DIR right from their names alone: staging
// only → removed; replaced + staging (killed in 1) → the replaced entries go back; replaced +
// incoming (killed in 3) → the rest of the complete new output goes in; replaced only → removed.
//
// Destroyed without a commit, it leaves DIR as it found it: the staging folder, the lock file
// and the folders it made are removed.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "screwmesh/output/dir_lock.h"
#include "screwmesh/output/leftovers.h"

namespace screwmesh::output {

class OutputFolder {
 public:
  // single: DIR is one run's output; batch: DIR holds one such folder per spec.
  enum class Layout { single, batch };

  // Prepares dir as above; throws core::InputError naming "--out DIR" when it is refused.
  OutputFolder(const std::filesystem::path& dir, Layout layout);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // DIR as given (absolute), and the staging folder inside it: single, the output itself;
  // batch, one sub-folder per job.
  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& staging() const { return staging_; }

  // Moves the staged entries `names` into DIR (single: every staged entry, replacing all of the
  // earlier output; batch: the folders of the jobs that succeeded, each replacing its namesake).
  // Returns false, with DIR as it was, when keep_going() says no before the point of no return;
  // throws core::OutputError, with DIR as it was, when a move fails, and core::InputError when
  // DIR was given something else than an earlier output while the run worked.
  // Test hook: SCREWMESH_TEST_FAIL_COMMIT_STEP=K makes the K-th move fail (rollback is tested).
  bool commit(const std::vector<std::string>& names, const std::function<bool()>& keep_going);

 private:
  struct Move {
    std::filesystem::path from, to;
  };
  void make_dirs();
  void lock();
  void move(const std::filesystem::path& from, const std::filesystem::path& to);
  void roll_back();
  // Throws core::InputError naming what in DIR is not an earlier output; `when` is added to it.
  void refuse_what_is_in_the_way(const std::string& when) const;

  std::filesystem::path dir_;
  Layout layout_;
  std::vector<std::filesystem::path> made_;  // folders this run created, outermost first
  std::optional<DirLock> lock_;
  std::string id_;                           // names this run's hidden folders
  std::filesystem::path staging_;
  std::vector<Move> moves_;                  // of the commit in progress, to undo in reverse
  bool committed_ = false;
  int fail_at_ = 0;                          // the test hook's K (0: off)
  int moved_ = 0;                            // moves tried so far
};

}  // namespace screwmesh::output
