#include "screwmesh/output/earlier_output.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "screwmesh/output/dir_lock.h"
#include "screwmesh/spec/json_io.h"
#include "screwmesh/report/report_html.h"

namespace screwmesh::output {

using nlohmann::json;
using report::kReportAssets;

namespace fs = std::filesystem;

namespace {

// Every run writes these beside the paths its manifest lists, and report.html's assets in
// kReportAssets (report_html.h), all of whose files are the run's.
const std::set<std::string> kAlwaysWritten = {"manifest.json", "report.json", "report.html"};

// A manifest is read whole to be judged; a larger one is no manifest this tool wrote.
constexpr std::uintmax_t kManifestMaxBytes = 64u << 20;

// True for a relative path of plain components ("figures/a.png"), never "..", "." or absolute.
bool plain_relative(const std::string& text) {
  if (text.empty() || text.front() == '/' || text.back() == '/') return false;
  std::stringstream parts(text);
  for (std::string part; std::getline(parts, part, '/');)
    if (part.empty() || part == "." || part == "..") return false;
  return true;
}

// The path of one manifest row, when the row has the shape screwmesh writes.
bool row_path(const json& row, bool figure, std::string& path) {
  if (!row.is_object() || !row.contains("path") || !row["path"].is_string()) return false;
  const bool shaped = figure
      ? row.contains("width") && row["width"].is_number_integer() && row.contains("height") &&
            row["height"].is_number_integer()
      : row.contains("part") && row["part"].is_string() && row.contains("format") && row["format"].is_string() &&
            row.contains("triangles") && row["triangles"].is_number_integer() && row.contains("valid") &&
            row["valid"].is_boolean();
  path = row["path"].get<std::string>();
  return shaped && plain_relative(path);
}

// The files an earlier output's manifest accounts for, or why manifest.json is not one we wrote.
std::string accounted_files(const fs::path& manifest_path, std::set<std::string>& files) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(manifest_path, ec)))
    return "is not a regular file";
  if (fs::file_size(manifest_path, ec) > kManifestMaxBytes || ec) return "is not a screwmesh manifest (too large)";
  std::ifstream in(manifest_path, std::ios::binary);
  const json m = json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("outputs") || !m["outputs"].is_array() ||
      !m.contains("figures") || !m["figures"].is_array())
    return "is not a screwmesh manifest (no \"outputs\" and \"figures\" lists)";
  files = kAlwaysWritten;
  for (const char* list : {"outputs", "figures"}) {
    for (const json& row : m[list]) {
      std::string path;
      if (!row_path(row, std::string(list) == "figures", path))
        return std::string("is not a screwmesh manifest (a row of \"") + list + "\" is not one it writes)";
      files.insert(path);
      // The OBJ writer (assimp) puts the materials beside the OBJ; the manifest lists the OBJ.
      if (fs::path(path).extension() == ".obj") files.insert(fs::path(path).replace_extension(".mtl").string());
    }
  }
  return "";
}

// Every entry under dir but the lock and `own` (and what is in it), relative, sorted (so that
// the entry named in a refusal is always the same).
std::vector<fs::path> entries_under(const fs::path& dir, const fs::path& own) {
  std::vector<fs::path> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path rel = it->path().lexically_relative(dir);  // fs::relative would follow symlinks
    if (!own.empty() && rel == own) it.disable_recursion_pending();
    else if (rel != kLockName) out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::string single_in_the_way(const fs::path& dir, const fs::path& own) {
  const std::vector<fs::path> entries = entries_under(dir, own);
  if (entries.empty()) return "";
  if (!fs::exists(fs::symlink_status(dir / "manifest.json")))
    return entries.front().string() + ": not from an earlier screwmesh run (there is no manifest.json)";
  std::set<std::string> files;
  if (std::string why = accounted_files(dir / "manifest.json", files); !why.empty()) return "manifest.json: " + why;
  std::set<std::string> folders;
  for (const std::string& f : files)
    for (fs::path p = fs::path(f).parent_path(); !p.empty(); p = p.parent_path()) folders.insert(p.string());
  for (const fs::path& rel : entries) {
    const fs::file_status s = fs::symlink_status(dir / rel);
    const bool assets = rel == kReportAssets ? fs::is_directory(s) : rel.parent_path() == kReportAssets && fs::is_regular_file(s);
    const bool ours = assets || (fs::is_directory(s) ? folders.count(rel.string()) > 0
                                                     : fs::is_regular_file(s) && files.count(rel.string()) > 0);
    if (!ours) return rel.string() + ": not part of the earlier screwmesh output (its manifest.json does not list it)";
  }
  return "";
}

std::string batch_in_the_way(const fs::path& dir, const fs::path& own) {
  for (const fs::path& rel : entries_under(dir, own)) {
    if (rel.has_parent_path()) continue;  // judged with the folder it is in
    if (!fs::is_directory(fs::symlink_status(dir / rel)))
      return rel.string() + ": not the folder of an earlier screwmesh batch job";
    if (!fs::exists(fs::symlink_status(dir / rel / "manifest.json")))
      return rel.string() + ": not from an earlier screwmesh run (there is no " + rel.string() + "/manifest.json)";
    if (std::string why = single_in_the_way(dir / rel); !why.empty()) return rel.string() + "/" + why;
  }
  return "";
}

}  // namespace screwmesh::output
