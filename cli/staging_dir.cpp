#include "staging_dir.h"

#include <fstream>
#include <random>
#include <stdexcept>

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

fs::path StagingDir::stage(const std::string& relative) {
  const fs::path p = tmp_ / relative;
  fs::create_directories(p.parent_path());
  files_.push_back(relative);
  return p;
}

void StagingDir::write_text(const std::string& relative, const std::string& text) {
  const fs::path p = stage(relative);
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + (dest_ / relative).string());
}

void StagingDir::commit() {
  fs::create_directories(dest_);
  for (const std::string& rel : files_) {
    const fs::path target = dest_ / rel;
    fs::create_directories(target.parent_path());
    fs::rename(tmp_ / rel, target);  // same file system: atomic per file
  }
  committed_ = true;
  fs::remove_all(tmp_);
}

}  // namespace screwmesh::cli
