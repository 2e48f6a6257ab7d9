// The STL trap: assimp writes a facet's normal as the average of its vertex normals, so a shared
// vertex would tilt every facet normal around it. write_mesh gives every facet vertices of its own;
// read back byte by byte (binary) and line by line (ASCII), every written normal is the normal of
// the facet's written corners, and points outward.
#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

struct Facet {
  Vec3 normal;
  Vec3 corner[3];
};

std::vector<Facet> read_binary_stl(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  char header[80];
  std::uint32_t n = 0;
  in.read(header, 80).read(reinterpret_cast<char*>(&n), 4);
  std::vector<Facet> facets(n);
  for (auto& f : facets) {
    float v[12];
    std::uint16_t attribute;
    in.read(reinterpret_cast<char*>(v), sizeof v).read(reinterpret_cast<char*>(&attribute), 2);
    f.normal = Vec3(v[0], v[1], v[2]);
    for (int k = 0; k < 3; ++k) f.corner[k] = Vec3(v[3 + 3 * k], v[4 + 3 * k], v[5 + 3 * k]);
  }
  EXPECT_TRUE(in.good());
  EXPECT_EQ(std::filesystem::file_size(p), 84u + 50u * n);
  EXPECT_NE(std::string(header, 5), "solid");  // else readers take it for ASCII
  return facets;
}

std::vector<Facet> read_ascii_stl(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<Facet> facets;
  std::string word;
  int corner = 0;
  while (in >> word) {
    if (word == "normal") {
      facets.emplace_back();
      in >> facets.back().normal.x() >> facets.back().normal.y() >> facets.back().normal.z();
      corner = 0;
    } else if (word == "vertex") {
      Vec3& c = facets.back().corner[corner++];
      in >> c.x() >> c.y() >> c.z();
    }
  }
  return facets;
}

void expect_own_outward_normals(const std::vector<Facet>& facets, const TriangleMesh& solid) {
  const Vec3 centre = 0.5 * (bounding_box(solid).lo + bounding_box(solid).hi);
  double worst = 0;
  for (const auto& f : facets) {
    const Vec3 own = (f.corner[1] - f.corner[0]).cross(f.corner[2] - f.corner[0]).normalized();
    worst = std::max(worst, (f.normal - own).norm());
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-6);
    EXPECT_GT(f.normal.dot((f.corner[0] + f.corner[1] + f.corner[2]) / 3.0 - centre), 0.0);  // convex solids
  }
  EXPECT_LT(worst, 1e-6) << "a written facet normal is not its facet's normal";
}

class StlFacetNormals : public ScratchDir {};

TEST_F(StlFacetNormals, BinaryNormalsAreTheFacetsOwn) {
  for (const auto& part : three_parts()) {
    if (part.name == "torus") continue;  // not convex: the outward test above needs a convex solid
    SCOPED_TRACE(part.name);
    const auto path = dir / (part.name + ".stl");
    export_::write_mesh(std::span(&part, 1), path, export_::MeshFormat::stl_binary);
    const auto facets = read_binary_stl(path);
    ASSERT_EQ(facets.size(), part.mesh.triangle_count());
    expect_own_outward_normals(facets, part.mesh);
  }
}

TEST_F(StlFacetNormals, AsciiNormalsAreTheFacetsOwn) {
  for (const auto& part : three_parts()) {
    if (part.name == "torus") continue;
    SCOPED_TRACE(part.name);
    const auto path = dir / (part.name + ".stl");
    export_::write_mesh(std::span(&part, 1), path, export_::MeshFormat::stl_ascii);
    const auto facets = read_ascii_stl(path);
    ASSERT_EQ(facets.size(), part.mesh.triangle_count());
    expect_own_outward_normals(facets, part.mesh);
  }
}

TEST_F(StlFacetNormals, CubeFacetNormalsAreExactlyAxisAligned) {
  // On a cube, averaged vertex normals would point along body diagonals: (±1, ±1, ±1)/√3 mixes.
  const core::Part cube_part{"cube", cube(2.0, Vec3(0.25, 0.5, -0.75)), Vec3(0.5, 0.5, 0.5)};
  const auto path = dir / "cube.stl";
  export_::write_mesh(std::span(&cube_part, 1), path, export_::MeshFormat::stl_binary);
  for (const auto& f : read_binary_stl(path)) {
    EXPECT_EQ(f.normal.cwiseAbs().maxCoeff(), 1.0);
    EXPECT_EQ(f.normal.cwiseAbs().sum(), 1.0);
  }
}

}  // namespace
}  // namespace screwmesh::test
