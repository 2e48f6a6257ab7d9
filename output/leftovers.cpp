#include "screwmesh/output/leftovers.h"

#include <map>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "screwmesh/core/error.h"

namespace screwmesh::output {

namespace fs = std::filesystem;

namespace {

// The hidden folders one killed run left.
struct Left {
  bool staging = false, incoming = false, replaced = false;
};

void remove_tree(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
  if (ec) throw core::OutputError(p.string() + ": cannot remove what a killed run left (" + ec.message() + ")");
}

// Moves every entry of `from` into dir, except where dir has one of that name already.
void move_back(const fs::path& from, const fs::path& dir) {
  std::vector<fs::path> entries;  // listed first: a folder is not changed while it is read
  for (const auto& e : fs::directory_iterator(from)) entries.push_back(e.path());
  for (const fs::path& entry : entries) {
    const fs::path to = dir / entry.filename();
    std::error_code ec;
    if (fs::exists(fs::symlink_status(to))) continue;
    fs::rename(entry, to, ec);
    if (ec) throw core::OutputError(to.string() + ": cannot restore what a killed run moved (" + ec.message() + ")");
  }
}

// The id of a hidden folder name, and which of the three it is.
bool parse(const std::string& name, std::string& id, bool Left::*& kind) {
  for (const auto& [prefix, k] : {std::pair{kStagingPrefix, &Left::staging}, std::pair{kIncomingPrefix, &Left::incoming},
                                  std::pair{kReplacedPrefix, &Left::replaced}}) {
    if (name.rfind(prefix, 0) == 0 && name.size() > std::string(prefix).size()) {
      id = name.substr(std::string(prefix).size());
      kind = k;
      return true;
    }
  }
  return false;
}

}  // namespace

void recover_leftovers(const fs::path& dir) {
  std::map<std::string, Left> runs;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string id;
    bool Left::*kind = nullptr;
    if (e.is_directory() && !e.is_symlink() && parse(e.path().filename().string(), id, kind)) runs[id].*kind = true;
  }
  for (const auto& [id, left] : runs) {
    const fs::path staging = dir / (kStagingPrefix + id), incoming = dir / (kIncomingPrefix + id),
                   replaced = dir / (kReplacedPrefix + id);
    if (left.replaced && left.incoming) move_back(incoming, dir);       // killed in step 3: finish it
    else if (left.replaced && left.staging) move_back(replaced, dir);   // killed in step 1: undo it
    for (const fs::path& p : {staging, incoming, replaced}) remove_tree(p);
  }
}

}  // namespace screwmesh::output
