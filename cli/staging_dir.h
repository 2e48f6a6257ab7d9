#pragma once
// StagingDir: all-or-nothing output. Files are written into a hidden temporary folder beside the
// destination; commit() renames each into the destination. A StagingDir destroyed without commit
// removes everything it staged, so a failed run leaves no partial output file behind.
#include <filesystem>
#include <string>
#include <vector>

namespace screwmesh::cli {

class StagingDir {
 public:
  // dest: the output folder (created at commit if missing).
  explicit StagingDir(std::filesystem::path dest);
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;

  // Where to write the file that will end up as dest/relative.
  std::filesystem::path stage(const std::string& relative);
  // Writes text to dest/relative (staged).
  void write_text(const std::string& relative, const std::string& text);
  // Moves every staged file into dest; after this the staging folder is gone.
  void commit();

  const std::filesystem::path& destination() const { return dest_; }

 private:
  std::filesystem::path dest_;
  std::filesystem::path tmp_;
  std::vector<std::string> files_;
  bool committed_ = false;
};

}  // namespace screwmesh::cli
