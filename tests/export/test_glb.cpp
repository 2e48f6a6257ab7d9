// The glTF binary file: lengths in metres (glTF's unit) so that viewers show true size, one node,
// mesh and material per part, no abort in assimp's glb2 writer on the scenes we write (assimp issue
// 4727: a double-typed material property trips a rapidjson assertion; the file is now written by
// screwmesh itself), and the Khronos validator reports no error, warning or info.
#include <cstring>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "export_fixture.h"
#include "gltf_validator.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

// The JSON chunk of a .glb (header: magic, version, length; chunk: length, type "JSON").
nlohmann::json glb_json(const std::filesystem::path& p) {
  const std::string bytes = slurp(p);
  std::uint32_t word[5];
  std::memcpy(word, bytes.data(), sizeof word);
  EXPECT_EQ(word[0], 0x46546C67u);  // "glTF"
  EXPECT_EQ(word[1], 2u);
  EXPECT_EQ(word[2], bytes.size());
  EXPECT_EQ(word[4], 0x4E4F534Au);  // "JSON"
  return nlohmann::json::parse(bytes.substr(20, word[3]));
}

class Glb : public ScratchDir {};

TEST_F(Glb, PositionsAreInMetresAndEveryPartHasANodeMeshAndColour) {
  const auto parts = three_parts();
  const auto path = dir / "assembly.glb";
  export_::write_mesh(parts, path, export_::MeshFormat::glb);
  const auto j = glb_json(path);
  ASSERT_EQ(j["meshes"].size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    SCOPED_TRACE(parts[i].name);
    const auto& mesh = j["meshes"][i];
    EXPECT_EQ(mesh["name"], parts[i].name);
    const auto& primitive = mesh["primitives"][0];
    EXPECT_FALSE(primitive["attributes"].contains("NORMAL"));  // readers compute flat normals (write_glb.h)
    const auto& position = j["accessors"][primitive["attributes"]["POSITION"].get<int>()];
    const Box box = bounding_box(parts[i].mesh);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(position["max"][k].get<double>(), 1e-3 * box.hi[k], 1e-9);
      EXPECT_NEAR(position["min"][k].get<double>(), 1e-3 * box.lo[k], 1e-9);
    }
    const auto& pbr = j["materials"][primitive["material"].get<int>()]["pbrMetallicRoughness"];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(pbr["baseColorFactor"][k].get<double>(), parts[i].color[k], 1e-7);
    EXPECT_EQ(pbr["metallicFactor"], 0.0);
  }
  int named_nodes = 0;
  for (const auto& node : j["nodes"])
    for (const auto& p : parts) named_nodes += node.value("name", "") == p.name && node.contains("mesh");
  EXPECT_EQ(named_nodes, int(parts.size()));
}

TEST_F(Glb, AwkwardNamesAndSinglePartsWriteAndReadBack) {
  // Names that stress the JSON writer: quotes, backslashes, non-ASCII, a name equal to the file's.
  const std::vector<core::Part> parts = {
      {"link-1 \"quoted\" \\ back", cube(1.0, Vec3(0, 0, 0)), Vec3(1, 1, 1)},
      {"cylindroïde-β", icosphere(1.0, Vec3(3, 0, 0), 1), Vec3(0, 0, 0)},
      {"awkward", torus(2.0, 0.5, Vec3(-5, 0, 0), 12, 8), Vec3(0.5, 0.25, 0.125)}};
  const auto path = dir / "awkward.glb";
  export_::write_mesh(parts, path, export_::MeshFormat::glb);
  const auto back = export_::import_parts(path);
  ASSERT_EQ(back.size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) EXPECT_EQ(back[i].name, parts[i].name);
}

TEST_F(Glb, KhronosValidatorFindsNoErrorWarningOrInfo) {
  const auto parts = three_parts();
  std::vector<std::filesystem::path> files = {dir / "assembly.glb"};
  export_::write_mesh(parts, files[0], export_::MeshFormat::glb);
  for (const auto& p : parts) {
    files.push_back(dir / (p.name + ".glb"));
    export_::write_mesh(std::span(&p, 1), files.back(), export_::MeshFormat::glb);
  }
  expect_gltf_valid(files);
}

}  // namespace
}  // namespace screwmesh::test
