#pragma once
// StagingDir: all-or-nothing output. Files are written into a hidden temporary folder beside the
// destination; commit() moves every file found there into the destination. A StagingDir destroyed
// without commit removes everything staged, so a failed run leaves no partial output file behind.
#include <filesystem>
#include <string>

namespace screwmesh::cli {

class StagingDir {
 public:
  // dest: the output folder (created at commit if missing).
  explicit StagingDir(std::filesystem::path dest);
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;

  // The staging folder: what is written under it appears under the destination at commit().
  const std::filesystem::path& root() const { return tmp_; }
  // Writes text to dest/relative (staged).
  void write_text(const std::string& relative, const std::string& text);
  // Moves every staged file into dest (renames: same file system); the staging folder is gone after.
  void commit();

 private:
  std::filesystem::path dest_;
  std::filesystem::path tmp_;
};

}  // namespace screwmesh::cli
