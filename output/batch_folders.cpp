#include "screwmesh/output/batch_folders.h"

#include <filesystem>
#include <set>

namespace screwmesh::output {

namespace {

// A spec's own folder name: a stem no path can read as "..", a hidden entry or a sub-folder.
std::string plain_name(const std::string& spec) {
  if (spec == "-") return "stdin";
  const std::string stem = std::filesystem::path(spec).stem().string();
  std::string name;
  for (const char c : stem.substr(0, 64)) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-' || (c == '.' && !name.empty());
    name += plain ? c : '_';
  }
  // A trailing dot goes too: ".." is never a name, nor is a name that some file systems trim.
  for (auto it = name.rbegin(); it != name.rend() && *it == '.'; ++it) *it = '_';
  return name.empty() ? "spec" : name;
}

}  // namespace

std::vector<std::string> batch_folders(const std::vector<std::string>& specs) {
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const std::string& s : specs) names.push_back(plain_name(s));
  // First come keep their own name; every other spec's own name is reserved before any
  // numbering, so that a numbered name never takes one a later spec needs.
  std::vector<bool> keeps(names.size(), false);
  for (std::size_t i = 0; i < names.size(); ++i) keeps[i] = taken.insert(names[i]).second;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (keeps[i]) continue;
    std::string candidate;
    for (int n = 2; !taken.insert(candidate = names[i] + "-" + std::to_string(n)).second; ++n) {
    }
    names[i] = candidate;
  }
  return names;
}

}  // namespace screwmesh::output
