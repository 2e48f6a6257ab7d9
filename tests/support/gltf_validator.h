#pragma once
// The Khronos glTF validator (npm gltf-validator, installed into .node/ by scripts/setup) run on
// files through scripts/validate_gltf.js: one JSON report line per file.
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace screwmesh::test {

// Runs the validator on files (one node start: ~2 s); its exit code (3: validator not installed,
// -1: no node) and output.
inline int run_gltf_validator(const std::vector<std::filesystem::path>& files, std::string& output) {
  if (std::system("node --version > /dev/null 2>&1") != 0) return -1;
  std::string cmd = "node '" SCREWMESH_SOURCE_DIR "/scripts/validate_gltf.js'";
  for (const auto& f : files) cmd += " '" + f.string() + "'";
  cmd += " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

// Every file validates with no error, no warning and no info. Fails (never skips) without node
// or the validator: scripts/setup installs both.
inline void expect_gltf_valid(const std::vector<std::filesystem::path>& files) {
  std::string out;
  const int code = run_gltf_validator(files, out);
  ASSERT_NE(code, -1) << "node is not installed (scripts/setup installs nodejs and npm)";
  ASSERT_NE(code, 3) << "gltf-validator is not installed (scripts/setup: npm install --prefix .node gltf-validator)";
  ASSERT_EQ(code, 0) << out;
  std::istringstream lines(out);
  std::size_t reports = 0;
  for (std::string line; std::getline(lines, line); ++reports) {
    const auto report = nlohmann::json::parse(line);
    EXPECT_EQ(report["errors"], 0) << line;
    EXPECT_EQ(report["warnings"], 0) << line;
    EXPECT_EQ(report["infos"], 0) << line;
  }
  EXPECT_EQ(reports, files.size()) << out;
}

}  // namespace screwmesh::test
