#include "screwmesh/output/output_folder.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <system_error>

#include "screwmesh/output/earlier_output.h"
#include "screwmesh/core/error.h"

namespace screwmesh::output {

namespace fs = std::filesystem;

namespace {

// Entries of dir that a single run's commit replaces: all but the lock and the run's own staging.
std::vector<std::string> replaced_entries(const fs::path& dir, const fs::path& staging) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLockName && e.path() != staging) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string fresh_id() {
  std::random_device rd;
  return std::to_string(::getpid()) + "-" + std::to_string(rd());
}

}  // namespace

OutputFolder::OutputFolder(const fs::path& dir, Layout layout)
    : dir_(fs::absolute(dir).lexically_normal()), layout_(layout), id_(fresh_id()) {
  if (!dir_.has_filename()) dir_ = dir_.parent_path();  // "out/" → "out"
  if (const char* k = std::getenv("SCREWMESH_TEST_FAIL_COMMIT_STEP")) fail_at_ = std::atoi(k);
  try {
    lock();
    recover_leftovers(dir_);
    refuse_what_is_in_the_way("");
    staging_ = dir_ / (kStagingPrefix + id_);
    fs::create_directory(staging_);
  } catch (...) {
    lock_.reset();
    std::error_code ec;
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove(*it, ec);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
  lock_.reset();
  // Innermost first; a folder something else has put a file into since stays.
  if (!committed_)
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove(*it, ec);
}

// DIR and each missing parent, outermost first, each remembered so that a failed run removes it.
void OutputFolder::make_dirs() {
  std::vector<fs::path> missing;
  for (fs::path p = dir_; !p.empty() && !fs::exists(fs::symlink_status(p)); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  const std::string field = "--out " + dir_.string();
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    std::error_code ec;
    if (fs::create_directory(*it, ec)) made_.push_back(*it);
    else if (ec) throw core::InputError(field, "cannot make " + it->string() + " (" + ec.message() + ")");
  }
  std::error_code ec;
  if (!fs::is_directory(fs::status(dir_, ec))) throw core::InputError(field, "is not a folder");
}

// Locks DIR; when a failed run removed the DIR it had made between our mkdir and our lock, again.
void OutputFolder::lock() {
  for (int attempt = 0;; ++attempt) {
    make_dirs();
    try {
      lock_.emplace(dir_);
      return;
    } catch (const std::system_error& e) {
      if (attempt >= 16) throw core::InputError("--out " + dir_.string(), "keeps vanishing");
    }
  }
}

void OutputFolder::move(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (++moved_ == fail_at_) ec = std::make_error_code(std::errc::io_error);
  else fs::rename(from, to, ec);
  if (ec) throw core::OutputError(to.string() + ": cannot move the output into place (" + ec.message() + ")");
  moves_.push_back({from, to});
}

void OutputFolder::roll_back() {
  for (auto it = moves_.rbegin(); it != moves_.rend(); ++it) {
    std::error_code ec;
    if (it->from.empty()) fs::remove(it->to, ec);  // a folder the commit made
    else fs::rename(it->to, it->from, ec);
    if (ec)  // left as a killed run leaves it: the next run on DIR finishes the undoing
      throw core::OutputError(dir_.string() + ": cannot undo the commit (" + ec.message() + ")");
  }
  moves_.clear();
}

void OutputFolder::refuse_what_is_in_the_way(const std::string& when) const {
  const fs::path own = staging_.empty() ? fs::path() : staging_.filename();
  const std::string why = layout_ == Layout::single ? single_in_the_way(dir_, own) : batch_in_the_way(dir_, own);
  if (!why.empty()) throw core::InputError("--out " + dir_.string(), why + when + "; nothing was changed");
}

bool OutputFolder::commit(const std::vector<std::string>& names, const std::function<bool()>& keep_going) {
  // What a user put into DIR while the run worked is not the earlier output: it must not be
  // replaced with it.
  refuse_what_is_in_the_way(" (put there while the run worked)");
  const fs::path replaced = dir_ / (kReplacedPrefix + id_), incoming = dir_ / (kIncomingPrefix + id_);
  // A batch's failed jobs leave partial folders in staging: they must never reach DIR, not
  // even through the next run's finishing of a killed commit.
  std::vector<fs::path> unwanted;  // listed first: a folder is not changed while it is read
  for (const auto& e : fs::directory_iterator(staging_))
    if (std::find(names.begin(), names.end(), e.path().filename().string()) == names.end()) unwanted.push_back(e.path());
  for (const fs::path& p : unwanted) fs::remove_all(p);
  std::vector<std::string> old;
  if (layout_ == Layout::single) old = replaced_entries(dir_, staging_);
  else
    for (const std::string& n : names)
      if (fs::exists(fs::symlink_status(dir_ / n))) old.push_back(n);
  try {
    fs::create_directory(replaced);
    moves_.push_back({"", replaced});
    for (const std::string& n : old) move(dir_ / n, replaced / n);
    move(staging_, incoming);
    for (const std::string& n : names) move(incoming / n, dir_ / n);
  } catch (...) {
    roll_back();
    throw;
  }
  if (!keep_going()) {
    roll_back();
    return false;
  }
  committed_ = true;
  moves_.clear();
  // Past the point of no return: what fails to go here is removed by the next run on DIR.
  std::error_code ec;
  fs::remove_all(incoming, ec);
  fs::remove_all(replaced, ec);
  return true;
}

}  // namespace screwmesh::output
