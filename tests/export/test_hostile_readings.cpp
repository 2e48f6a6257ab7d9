// What the readers answer on files at the edges of their formats that are still valid (issue 19):
// each is read, as documented in import_mesh.h, rather than refused or crashed on; and the bounds
// that keep a small file from claiming large memory: 3MF inflated bytes, declared entry sizes.
#include <gtest/gtest.h>

#include "../../export/read_mesh_bytes.h"
#include "cli_runner.h"
#include "hostile_files.h"
#include "scratch_dir.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

using nlohmann::json;

class HostileReading : public ScratchDir {
 protected:
  std::filesystem::path put(const std::string& name, const std::string& bytes) const {
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
};

TEST_F(HostileReading, BigEndianPlyPolygonIsAFanWithTheMeanVertexColour) {
  std::string body;
  auto be32 = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (const auto& v : xyz) {
    for (float c : v) {
      std::uint32_t u;
      std::memcpy(&u, &c, 4);
      body += be32(u);
    }
    body += std::string("\xff\x00\x00", 3);
  }
  body += '\x04';  // (not "\x04" + be32(0) + …: GCC 12's -Wrestrict misfires on const char* + string&&)
  for (std::uint32_t i = 0; i < 4; ++i) body += be32(i);
  const auto path = put("quad.ply", ply("binary_big_endian",
                                        "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                        "element face 1\nproperty list uchar uint vertex_indices\n", body));
  const auto parts = export_::import_parts(path);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, "quad");
  EXPECT_EQ(parts[0].mesh.triangle_count(), 2u);
  EXPECT_EQ(parts[0].mesh.vertices.size(), 4u);
  EXPECT_EQ(parts[0].mesh.vertices[2], geom::Vec3(1, 1, 0));
  EXPECT_EQ(parts[0].color, geom::Vec3(1, 0, 0));
}

TEST_F(HostileReading, ObjNegativeAndSlashIndicesGroupsAndMtlColours) {
  put("c.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
  const auto path = put("g.obj",
                        "mtllib c.mtl missing.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\n"
                        "o first\nusemtl red\nf 1/1/1 2/2/2 3/3/3 4\ng second\nusemtl blue\nf -5//1 -4//1 -1//1\n");
  const auto parts = export_::import_parts(path);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "first");
  EXPECT_EQ(parts[0].mesh.triangle_count(), 2u);  // the quad as a fan
  EXPECT_EQ(parts[0].mesh.vertices.size(), 4u);   // only the positions it uses
  EXPECT_EQ(parts[0].color, geom::Vec3(1, 0, 0));
  EXPECT_EQ(parts[1].name, "second");
  EXPECT_EQ(parts[1].mesh.vertices.size(), 3u);
  EXPECT_EQ(parts[1].mesh.vertices[2], geom::Vec3(0, 0, 1));
  EXPECT_EQ(parts[1].color, geom::Vec3(0, 0, 1));
}

TEST_F(HostileReading, ObjWithoutItsMtlIsGreyAndNamedAfterTheFile) {
  const auto parts = export_::import_parts(put("lone.obj", "mtllib gone.mtl\nusemtl x\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, "lone");
  EXPECT_EQ(parts[0].color, core::Part{}.color);
}

TEST_F(HostileReading, GlbNodeChainTenThousandDeepIsReadWithoutRecursion) {
  json j = triangle_gltf();
  j["nodes"] = json::array();
  for (int i = 0; i < 10000; ++i) j["nodes"].push_back({{"children", {i + 1}}, {"translation", {0.001, 0, 0}}});
  j["nodes"].push_back({{"name", "leaf"}, {"mesh", 0}});
  const auto parts = export_::import_parts(put("deep.glb", glb(j, triangle_bin())));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, "leaf");
  EXPECT_NEAR(parts[0].mesh.vertices[0].x(), 10000.0, 1e-6);  // 10000 × 1 mm along x
}

TEST_F(HostileReading, GlbStripUnderTrsIsReadInMillimetresZUp) {
  json j = triangle_gltf();
  j["nodes"][0]["translation"] = {0, 0.5, 0};  // glTF +Y up: the model's +Z
  j["meshes"][0]["primitives"][0]["mode"] = 5;
  const auto parts = export_::import_parts(put("strip.glb", glb(j, triangle_bin())));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh.triangle_count(), 1u);
  EXPECT_NEAR(parts[0].mesh.vertices[0].z(), 500.0, 1e-9);
  EXPECT_NEAR(parts[0].mesh.vertices[2].y(), 0.0, 1e-9);
  EXPECT_NEAR(parts[0].mesh.vertices[2].z(), 1500.0, 1e-9);  // (0, 1, 0) m → (0, 0, 1000) mm, + 500
}

TEST_F(HostileReading, ThreeMfComponentsTransformsColoursAndEntities) {
  const std::string model = model_xml(
      R"(<basematerials id="7"><base name="a" displaycolor="#FF0000"/><base name="b" displaycolor="#00FF00FF"/></basematerials>)" +
          kTriangleObject +
          R"(<object id="2" name="pair &amp; &#x3b2;" pid="7" pindex="1"><components><component objectid="1"/>)"
          R"(<component objectid="1" transform="1 0 0 0 1 0 0 0 1 10 0 0"/></components></object>)",
      R"(<item objectid="2" transform="1 0 0 0 1 0 0 0 1 0 0 5"/>)");
  const auto parts = export_::import_parts(put("c.3mf", zip_bytes(dir / "z.zip", {{"3D/3dmodel.model", model}})));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, "pair & \xce\xb2");
  EXPECT_EQ(parts[0].color, geom::Vec3(0, 1, 0));
  EXPECT_EQ(parts[0].mesh.triangle_count(), 2u);
  EXPECT_EQ(parts[0].mesh.vertices[3], geom::Vec3(10, 0, 5));
}

// The issue's 3.1 MB package whose model inflates to gigabytes, at a scale a test can make: the
// same reader with an 8 MiB cap refuses a model that inflates to 32 MiB as it passes the cap.
TEST_F(HostileReading, ZipBombIsRefusedAtTheInflatedByteCap) {
  const std::string model = model_xml(std::string(32 << 20, ' '), "");
  const std::string bytes = zip_bytes(dir / "bomb.zip", {{"3D/3dmodel.model", model}});
  EXPECT_LT(bytes.size(), 1u << 20);
  export_::ReadLimits limits;
  limits.inflated_bytes = 8 << 20;
  try {
    export_::read_mesh_bytes(bytes, ".3mf", "bomb", "bomb.3mf", limits, [](const std::string&) { return std::nullopt; });
    ADD_FAILURE() << "a zip bomb was read";
  } catch (const core::InputError& e) {
    EXPECT_NE(e.reason.find("inflates to more than the"), std::string::npos) << e.reason;
  }
  limits.inflated_bytes = 64 << 20;  // the same package under a cap it stays within: read, no triangle
  try {
    export_::read_mesh_bytes(bytes, ".3mf", "bomb", "bomb.3mf", limits, [](const std::string&) { return std::nullopt; });
    ADD_FAILURE() << "a model of no object was read";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "bomb.3mf");
    EXPECT_EQ(e.reason, "the file holds no triangle");
  }
}

// An entry whose headers declare 4 GiB inflated is refused before one byte is inflated. Both the
// local header and the central directory declare it: libzip refuses a package whose two disagree
// ("Zip archive inconsistent") before the reader could look at the size.
TEST_F(HostileReading, HugeDeclaredEntrySizeIsRefusedBeforeReading) {
  std::string bytes = zip_bytes(dir / "z.zip", {{"3D/3dmodel.model", model_xml(kTriangleObject, R"(<item objectid="1"/>)")}});
  const auto local = bytes.find("PK\x03\x04"), central = bytes.find("PK\x01\x02");
  ASSERT_NE(local, std::string::npos);
  ASSERT_NE(central, std::string::npos);
  std::memcpy(bytes.data() + local + 22, "\xf0\xff\xff\xff", 4);    // uncompressed size
  std::memcpy(bytes.data() + central + 24, "\xf0\xff\xff\xff", 4);
  const auto path = put("declared.3mf", bytes);
  try {
    export_::import_parts(path);
    ADD_FAILURE() << "read";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, path.string());
    EXPECT_EQ(e.reason, "3MF entry '3D/3dmodel.model' inflates to more than the " +
                            std::to_string(export_::ReadLimits{}.inflated_bytes) +
                            " bytes left of the reading limit (it declares 4294967280)");
  }
}

TEST_F(HostileReading, FileOverTheByteLimitIsRefusedBeforeItIsRead) {
  const auto path = dir / "sparse.stl";
  std::filesystem::resize_file(put("sparse.stl", ""), (std::uintmax_t(1) << 30) + 1);  // sparse: no disk used
  try {
    export_::import_parts(path);
    ADD_FAILURE() << "read";
  } catch (const core::InputError& e) {
    EXPECT_NE(e.reason.find("over the reading limit of 1073741824"), std::string::npos) << e.reason;
  }
}

TEST_F(HostileReading, CheckExitsTwoWithOneLineOnTheIssuesPlyFiles) {
  const auto minus5 = put("minus5.ply", ply("ascii", kTriangleHeader, "0 0 0\n1 0 0\n0 1 0\n3 0 1 -5\n"));
  const auto big = put("big.ply", ply("ascii", kTriangleHeader, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2147483647\n"));
  const auto shortv = put("short.ply", ply("binary_little_endian", kTriangleHeader, std::string(20, '\0')));
  expect_input_error(run_cli("check " + minus5.string()), "face 0: vertex index -5 out of range [0, 3)");
  expect_input_error(run_cli("check " + big.string()), "vertex index 2147483647 out of range");
  expect_input_error(run_cli("check " + shortv.string()), "short.ply");
  const auto glb_file = put("lying.glb", glb(triangle_gltf(), triangle_bin(), 0xFFFFFFF0));
  expect_input_error(run_cli("check " + glb_file.string()), "JSON chunk length 4294967280");
}

}  // namespace
}  // namespace screwmesh::test
