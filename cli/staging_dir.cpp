#include "staging_dir.h"

#include <fstream>
#include <random>
#include <stdexcept>
#include <vector>

namespace screwmesh::cli {

namespace fs = std::filesystem;

StagingDir::StagingDir(fs::path dest) : dest_(std::move(dest)) {
  const fs::path parent = fs::absolute(dest_).parent_path();
  fs::create_directories(parent);
  std::random_device rd;
  tmp_ = parent / (".screwmesh-staging-" + dest_.filename().string() + "-" + std::to_string(rd()));
  fs::create_directories(tmp_);
}

StagingDir::~StagingDir() {
  std::error_code ec;
  fs::remove_all(tmp_, ec);
}

void StagingDir::write_text(const std::string& relative, const std::string& text) {
  const fs::path p = tmp_ / relative;
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + (dest_ / relative).string());
}

void StagingDir::commit() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(tmp_))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), tmp_));
  fs::create_directories(dest_);
  for (const fs::path& rel : files) {
    fs::create_directories((dest_ / rel).parent_path());
    fs::rename(tmp_ / rel, dest_ / rel);
  }
  fs::remove_all(tmp_);
}

}  // namespace screwmesh::cli
