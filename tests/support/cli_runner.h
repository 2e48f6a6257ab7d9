#pragma once
// Runs the built screwmesh executable with a JSON input and captures exit code, stdout and stderr.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace screwmesh::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `screwmesh ARGS`; when stdin_text is given it is piped to standard input.
inline CliResult run_cli(const std::string& args, const std::string& stdin_text = "") {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("screwmesh-cli-" + std::to_string(::getpid()) + "-" + std::to_string(std::rand()));
  std::filesystem::create_directories(dir);
  const auto in = dir / "in.json", out = dir / "out.txt", err = dir / "err.txt";
  std::ofstream(in) << stdin_text;
  const std::string cmd = std::string(SCREWMESH_EXE) + " " + args + " < " + in.string() + " > " +
                          out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove_all(dir);
  return r;
}

// Expects r to be the contract's refusal of bad input: exit code 2, nothing on stdout, and one
// line on stderr, "screwmesh: error: …", that contains `names` (the field and its reason).
inline void expect_input_error(const CliResult& r, const std::string& names) {
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("screwmesh: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace screwmesh::test
