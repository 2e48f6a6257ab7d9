#pragma once
// admesh, an outside STL checker (apt admesh), run on a file: `admesh -e -d -v` checks exact edge
// matching, facet orientation and normal values without repairing anything.
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <string>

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

}  // namespace screwmesh::test
