// screwmesh check through the executable: the contract's report, exit codes 0 / 3 / 2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "cli_runner.h"
#include "mesh_fixtures.h"

namespace screwmesh::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("screwmesh-check-" + std::to_string(::getpid()) + "-" +
                                               std::to_string(std::rand()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void write_ascii_stl(const fs::path& p, const TriangleMesh& m) {
  std::ofstream out(p);
  out.precision(17);
  out << "solid test\n";
  for (const auto& t : m.triangles) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (auto v : t) out << "   vertex " << m.vertices[v].x() << ' ' << m.vertices[v].y() << ' ' << m.vertices[v].z() << '\n';
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid test\n";
}

void write_binary_stl(const fs::path& p, const TriangleMesh& m) {
  std::ofstream out(p, std::ios::binary);
  char header[80] = "binary stl written by a test";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(m.triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    float f[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = static_cast<float>(m.vertices[t[k]][c]);
    out.write(reinterpret_cast<const char*>(f), sizeof f);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

void write_obj(const fs::path& p, const TriangleMesh& m) {
  std::ofstream out(p);
  out.precision(17);
  for (const auto& v : m.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : m.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

TEST(CliCheck, ValidFilesInEveryReadableFormatExitZero) {
  TempDir dir;
  write_ascii_stl(dir.path / "cube.stl", box_at(Vec3::Zero(), Vec3(2, 3, 4)));
  write_binary_stl(dir.path / "tetra.stl", unit_tetrahedron());
  write_obj(dir.path / "torus.obj", torus_mesh(10, 3, 24, 12));
  const auto r = run_cli("check " + (dir.path / "cube.stl").string() + " " + (dir.path / "tetra.stl").string() +
                         " " + (dir.path / "torus.obj").string());
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 3u);
  const json& cube = j["files"][0];
  EXPECT_EQ(cube["path"], (dir.path / "cube.stl").string());
  EXPECT_EQ(cube["triangles"], 12);
  EXPECT_EQ(cube["closed"], true);
  EXPECT_EQ(cube["manifold"], true);
  EXPECT_EQ(cube["outward"], true);
  EXPECT_EQ(cube["self_intersecting"], false);
  EXPECT_NEAR(cube["volume"].get<double>(), 24.0, 1e-12);
  EXPECT_EQ(cube["valid"], true);
  EXPECT_NEAR(j["files"][1]["volume"].get<double>(), 1.0 / 6.0, 1e-7);  // float32 coordinates
  EXPECT_EQ(j["files"][2]["triangles"], 24 * 12 * 2);
  EXPECT_EQ(j["files"][2]["valid"], true);
}

TEST(CliCheck, AnInvalidFileExitsThreeAndSaysWhy) {
  TempDir dir;
  write_ascii_stl(dir.path / "good.stl", box_at(Vec3::Zero(), Vec3::Ones()));
  write_ascii_stl(dir.path / "inverted.stl", inverted(box_at(Vec3::Zero(), Vec3::Ones())));
  TriangleMesh open = box_at(Vec3::Zero(), Vec3::Ones());
  open.triangles.resize(10);
  write_obj(dir.path / "open.obj", open);
  write_ascii_stl(dir.path / "overlap.stl", appended(box_at(Vec3::Zero(), Vec3::Ones()), box_at(Vec3::Constant(0.5), Vec3::Ones())));
  const auto r = run_cli("check " + (dir.path / "good.stl").string() + " " + (dir.path / "inverted.stl").string() +
                         " " + (dir.path / "open.obj").string() + " " + (dir.path / "overlap.stl").string());
  ASSERT_EQ(r.exit_code, 3) << r.err;
  const json f = json::parse(r.out)["files"];
  EXPECT_EQ(f[0]["valid"], true);
  EXPECT_EQ(f[1]["valid"], false);
  EXPECT_EQ(f[1]["outward"], false);
  EXPECT_LT(f[1]["volume"].get<double>(), 0);
  EXPECT_EQ(f[2]["closed"], false);
  EXPECT_EQ(f[2]["valid"], false);
  EXPECT_EQ(f[3]["self_intersecting"], true);
  EXPECT_EQ(f[3]["valid"], false);
}

TEST(CliCheck, UnreadableFileExitsTwoWithoutAReport) {
  TempDir dir;
  write_ascii_stl(dir.path / "good.stl", box_at(Vec3::Zero(), Vec3::Ones()));
  std::ofstream(dir.path / "junk.stl") << "this is not a mesh";
  for (const char* bad : {"missing.stl", "junk.stl"}) {
    const auto r = run_cli("check " + (dir.path / "good.stl").string() + " " + (dir.path / bad).string());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_TRUE(r.out.empty()) << bad;
    EXPECT_EQ(r.err.rfind("screwmesh: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace screwmesh::test
