#pragma once
// The run samples: samples/default.json first, then every samples/run_*.json by name.
#include <algorithm>
#include <filesystem>
#include <vector>

namespace screwmesh::test {

inline std::vector<std::filesystem::path> run_samples() {
  namespace fs = std::filesystem;
  std::vector<fs::path> out = {fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "default.json"};
  for (const auto& e : fs::directory_iterator(fs::path(SCREWMESH_SOURCE_DIR) / "samples"))
    if (e.path().filename().string().starts_with("run_")) out.push_back(e.path());
  std::sort(out.begin() + 1, out.end());
  return out;
}

}  // namespace screwmesh::test
