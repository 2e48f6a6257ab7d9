#pragma once
// The three-part scene the export tests write, and a scratch directory per test.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "closed_solids.h"
#include "scratch_dir.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {

// Parts at coordinates no float holds exactly, so that precision losses show.
inline std::vector<core::Part> three_parts() {
  return {{"cube-1", cube(10.0 / 3.0, Vec3(1.1, -2.3, 0.7)), Vec3(0.8, 0.1, 0.1)},
          {"icosphere", icosphere(7.123456789, Vec3(20.2, 3.3, -1.01), 3), Vec3(0.1, 0.6, 0.2)},
          {"torus", torus(12.5, 3.1, Vec3(-40.3, 7.7, 2.9), 48, 24), Vec3(0.2, 0.3, 0.9)}};
}

// The whole file as bytes.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace screwmesh::test
