#pragma once
// A scratch directory per test and the three-part scene the export tests write.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "closed_solids.h"

namespace screwmesh::test {

// Parts at coordinates no float holds exactly, so that precision losses show.
inline std::vector<geom::Part> three_parts() {
  return {{"cube-1", cube(10.0 / 3.0, Vec3(1.1, -2.3, 0.7)), Vec3(0.8, 0.1, 0.1)},
          {"icosphere", icosphere(7.123456789, Vec3(20.2, 3.3, -1.01), 3), Vec3(0.1, 0.6, 0.2)},
          {"torus", torus(12.5, 3.1, Vec3(-40.3, 7.7, 2.9), 48, 24), Vec3(0.2, 0.3, 0.9)}};
}

// The whole file as bytes.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class ScratchDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "-" + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir = std::filesystem::temp_directory_path() / ("screwmesh-export-" + std::to_string(::getpid()) + "-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  // Every entry of the scratch directory, names only, sorted.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  std::filesystem::path dir;
};

}  // namespace screwmesh::test
