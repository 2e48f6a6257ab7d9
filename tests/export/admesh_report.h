#pragma once
// admesh, an outside STL checker (apt admesh), run on a file: `admesh -e -d -v` checks exact edge
// matching, facet orientation and normal values without repairing anything. admesh 0.98 (Debian
// 12's) checks one solid a file: an ASCII STL of several solids (one a part, issue 27) it refuses as
// "syntactically very wrong", so such a file is split into one file a solid first (stl_solids).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace screwmesh::test {

inline bool admesh_installed() { return std::system("admesh --version > /dev/null 2>&1") == 0; }

// admesh's report of a file: "Label : number [number]" lines, by label (first number).
inline std::map<std::string, double> admesh_report(const std::filesystem::path& file) {
  const std::string cmd = "admesh -e -d -v '" + file.string() + "' 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  ::pclose(pipe);
  // admesh exits 0 whatever it finds: its text is the result. Two columns per line at most.
  static const std::regex field(R"(([A-Za-z][A-Za-z0-9 ]*[A-Za-z])\s*:\s*(-?[0-9.]+))");
  std::map<std::string, double> report;
  for (std::sregex_iterator it(out.begin(), out.end(), field), end; it != end; ++it)
    report.emplace((*it)[1].str(), std::stod((*it)[2].str()));
  return report;
}

// Every count of something admesh had to fix is 0.
inline void expect_nothing_fixed(const std::map<std::string, double>& r) {
  ASSERT_TRUE(r.contains("Number of facets")) << "admesh printed no report";
  for (const char* fix : {"Total disconnected facets", "Degenerate facets", "Edges fixed", "Facets removed",
                          "Facets added", "Facets reversed", "Backwards edges", "Normals fixed"})
    EXPECT_EQ(r.at(fix), 0) << fix;
}

// The solids of an STL file by name, in file order, each as a file admesh can read: an ASCII STL's
// `solid NAME` … `endsolid NAME` blocks copied to files of their own in `dir` (created); a binary
// STL is one solid, the file itself, named after its stem. A block left open fails the test.
inline std::vector<std::pair<std::string, std::filesystem::path>> stl_solids(const std::filesystem::path& file,
                                                                             const std::filesystem::path& dir) {
  std::ifstream in(file, std::ios::binary);
  std::string first(5, '\0');
  in.read(first.data(), 5);
  // A binary header may start with "solid" too: ASCII STL's facets say "facet normal".
  std::string rest{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (first != "solid" || rest.find("facet normal") == std::string::npos) return {{file.stem().string(), file}};
  std::istringstream text(first + rest);
  std::filesystem::create_directories(dir);
  std::vector<std::pair<std::string, std::filesystem::path>> solids;
  std::ofstream out;
  for (std::string line; std::getline(text, line);) {
    if (line.starts_with("solid ")) {
      EXPECT_FALSE(out.is_open()) << file << ": solid " << solids.back().first << " not closed before the next";
      solids.emplace_back(line.substr(6), dir / (std::to_string(solids.size() + 1) + ".stl"));
      out = std::ofstream(solids.back().second, std::ios::binary);
    }
    if (out.is_open()) out << line << '\n';
    if (line.starts_with("endsolid")) out.close();
  }
  EXPECT_FALSE(out.is_open()) << file << ": the last solid is not closed";
  return solids;
}

}  // namespace screwmesh::test
