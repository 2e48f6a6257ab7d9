// The files as an importer sees them, without welding by position (issue 16): every format that
// shares vertices (OBJ, PLY, glb, 3MF) holds each closed solid closed and 2-manifold by its own
// indices. OBJ is judged on its `f` lines' position indices, as Blender and MeshLab read them
// (assimp's OBJ reader gives each face corner a vertex of its own); the others through assimp with
// no post-processing but triangulation. Also what a user sees of each file at once: glb turns
// +Z up to glTF's +Y up on its root node and lists no extension, PLY carries the part colour per
// vertex, ASCII STL names its solid after the part.
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "export_fixture.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

using export_::MeshFormat;

// Every mesh of the file as assimp stores it (no JoinIdenticalVertices), one TriangleMesh each.
std::vector<TriangleMesh> assimp_meshes_as_stored(const std::filesystem::path& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate);
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  std::vector<TriangleMesh> out;
  for (unsigned m = 0; scene && m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    TriangleMesh t;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
      t.vertices.emplace_back(mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f)
      t.triangles.push_back({mesh.mFaces[f].mIndices[0], mesh.mFaces[f].mIndices[1], mesh.mFaces[f].mIndices[2]});
    out.push_back(std::move(t));
  }
  return out;
}

// The OBJ's triangles by position index (1-based `v` numbers in "f v/vt/vn" lines), one mesh per
// `o`/`g` group; positions unused.
std::vector<TriangleMesh> obj_meshes_as_stored(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<TriangleMesh> out;
  std::uint32_t positions = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") ++positions;
    if ((tag == "o" || tag == "g") && (out.empty() || !out.back().triangles.empty())) out.emplace_back();
    if (tag != "f") continue;
    if (out.empty()) out.emplace_back();
    std::array<std::uint32_t, 3> t{};
    for (auto& i : t) {
      std::string corner;
      words >> corner;
      i = std::uint32_t(std::stoul(corner.substr(0, corner.find('/')))) - 1;
    }
    out.back().triangles.push_back(t);
  }
  for (auto& m : out) m.vertices.resize(positions);
  return out;
}

class AsStored : public ScratchDir, public ::testing::WithParamInterface<MeshFormat> {};

TEST_P(AsStored, EverySolidIsClosedAndTwoManifoldByTheFilesOwnIndices) {
  const auto parts = three_parts();
  const auto path = dir / ("assembly" + std::string(export_::extension(GetParam())));
  export_::write_mesh(parts, path, GetParam());
  const auto meshes = GetParam() == MeshFormat::obj ? obj_meshes_as_stored(path) : assimp_meshes_as_stored(path);
  ASSERT_EQ(meshes.size(), export_::keeps_parts(GetParam()) ? parts.size() : 1u);
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_TRUE(closed_and_oriented(meshes[i]));
    triangles += meshes[i].triangle_count();
  }
  std::size_t expected = 0, vertices = 0;
  for (const auto& p : parts) expected += p.mesh.triangle_count(), vertices += p.mesh.vertices.size();
  EXPECT_EQ(triangles, expected);
  if (GetParam() != MeshFormat::obj) {  // each position once: as many vertices as the parts have
    std::size_t stored = 0;
    for (const auto& m : meshes) stored += m.vertices.size();
    EXPECT_EQ(stored, vertices);
  }
}

TEST_P(AsStored, AFileWithAHoleIsFoundOpen) {
  // The judgement can fail: a cube without one triangle is open as stored in every format.
  core::Part part{"cube-1", cube(2.0, Vec3(0.3, 0.1, 0.2)), Vec3(0.5, 0.5, 0.5)};
  part.mesh.triangles.pop_back();
  const auto path = dir / ("open" + std::string(export_::extension(GetParam())));
  export_::write_mesh(std::span(&part, 1), path, GetParam());
  const auto meshes = GetParam() == MeshFormat::obj ? obj_meshes_as_stored(path) : assimp_meshes_as_stored(path);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_FALSE(closed_and_oriented(meshes[0]));
}

INSTANTIATE_TEST_SUITE_P(SharedVertices, AsStored,
                         ::testing::Values(MeshFormat::obj, MeshFormat::ply, MeshFormat::glb, MeshFormat::threemf),
                         [](const auto& info) {
                           const std::string n(export_::format_name(info.param));
                           return n == "3mf" ? std::string("threemf") : n;
                         });

class WhatUsersSee : public ScratchDir {};

TEST_F(WhatUsersSee, GlbTurnsZUpToYUpOnItsRootAndListsNoExtension) {
  const auto parts = three_parts();
  const auto path = dir / "assembly.glb";
  export_::write_mesh(parts, path, MeshFormat::glb);
  const std::string bytes = slurp(path);
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  const auto j = nlohmann::json::parse(bytes.substr(20, json_length));
  EXPECT_FALSE(j.contains("extensionsUsed"));
  EXPECT_FALSE(j.contains("extensionsRequired"));
  const auto& root = j["nodes"][j["scenes"][0]["nodes"][0].get<int>()];
  ASSERT_TRUE(root.contains("rotation"));
  const double h = std::sqrt(0.5);
  const std::vector<double> q = root["rotation"];  // x, y, z, w: −90° about +X
  EXPECT_NEAR(q[0], -h, 1e-15);
  EXPECT_EQ(q[1], 0.0);
  EXPECT_EQ(q[2], 0.0);
  EXPECT_NEAR(q[3], h, 1e-15);
  EXPECT_EQ(root["children"].size(), parts.size());

  // What assimp (as any glTF reader) sees: the model's +Z is +Y; our reader turns it back.
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  ASSERT_NE(scene, nullptr);
  const aiMatrix4x4& m = scene->mRootNode->mTransformation;
  const aiVector3D up = m * aiVector3D(0, 0, 1);
  EXPECT_NEAR(up.y, 1.0, 1e-6);
  EXPECT_NEAR(up.z, 0.0, 1e-6);
  const auto back = export_::import_parts(path);
  ASSERT_EQ(back.size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i)
    EXPECT_LT(box_distance(bounding_box(back[i].mesh), bounding_box(parts[i].mesh)), 1e-6) << parts[i].name;
}

TEST_F(WhatUsersSee, PlyCarriesThePartColourPerVertex) {
  const auto parts = three_parts();
  const auto path = dir / "torus.ply";
  export_::write_mesh(std::span(&parts[2], 1), path, MeshFormat::ply);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  ASSERT_NE(scene, nullptr);
  ASSERT_EQ(scene->mNumMeshes, 1u);
  const aiMesh& mesh = *scene->mMeshes[0];
  ASSERT_TRUE(mesh.HasVertexColors(0));
  EXPECT_FALSE(mesh.HasNormals());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(mesh.mColors[0][v][k], parts[2].color[k], 0.5 / 255 + 1e-6);
}

// One solid a part, named after it (issue 27: the assembly was one solid named after the file).
TEST_F(WhatUsersSee, AsciiStlWritesOneSolidAPartNamedAfterIt) {
  const auto parts = three_parts();
  export_::write_mesh(std::span(&parts[1], 1), dir / "one.stl", MeshFormat::stl_ascii);
  export_::write_mesh(parts, dir / "assembly.stl", MeshFormat::stl_ascii);
  const std::string one = slurp(dir / "one.stl"), all = slurp(dir / "assembly.stl");
  EXPECT_TRUE(one.starts_with("solid icosphere\n"));
  EXPECT_TRUE(one.ends_with("endsolid icosphere\n"));
  // The solids in order, each closed before the next opens, holding its part's facets.
  std::size_t at = 0;
  for (const core::Part& p : parts) {
    const std::size_t open = all.find("solid " + p.name + "\n", at), close = all.find("endsolid " + p.name + "\n", at);
    ASSERT_EQ(open, at) << p.name;
    ASSERT_NE(close, std::string::npos) << p.name;
    const std::string body = all.substr(open, close - open);
    std::size_t facets = 0;
    for (std::size_t f = body.find("facet normal"); f != std::string::npos; f = body.find("facet normal", f + 1)) ++facets;
    EXPECT_EQ(facets, p.mesh.triangles.size()) << p.name;
    at = close + std::string("endsolid " + p.name + "\n").size();
  }
  EXPECT_EQ(at, all.size());
  EXPECT_EQ(all.find("assembly"), std::string::npos);
  // Read back, the solids are the parts' triangles together.
  std::size_t total = 0;
  for (const core::Part& p : parts) total += p.mesh.triangles.size();
  EXPECT_EQ(export_::import_parts(dir / "assembly.stl").at(0).mesh.triangles.size(), total);
  // assimp, as other readers, takes every solid: a mesh each, with its part's facets.
  const auto meshes = assimp_meshes_as_stored(dir / "assembly.stl");
  ASSERT_EQ(meshes.size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) EXPECT_EQ(meshes[i].triangles.size(), parts[i].mesh.triangles.size()) << parts[i].name;
}

}  // namespace
}  // namespace screwmesh::test
