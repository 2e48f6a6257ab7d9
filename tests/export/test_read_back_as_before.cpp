// The readers of issue 19 read every format screwmesh writes as assimp 5.2 read it before
// (import_parts through Assimp::Importer with JoinIdenticalVertices): the same parts in the same
// order, triangle and vertex counts, bounding boxes, and colours where the format carries them,
// names as written.
#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::test {
namespace {

using export_::MeshFormat;

struct Before {
  std::size_t triangles = 0, vertices = 0;
  Box box;
  geom::Vec3 colour;
};

// The parts as the assimp reader gave them: one per node with meshes, depth first, glTF turned
// to millimetres and +Z up.
void collect(const aiScene& s, const aiNode& n, const aiMatrix4x4& parent, double mm, std::vector<Before>& out) {
  const aiMatrix4x4 to_world = parent * n.mTransformation;
  if (n.mNumMeshes > 0) {
    TriangleMesh all;
    for (unsigned i = 0; i < n.mNumMeshes; ++i) {
      const aiMesh& m = *s.mMeshes[n.mMeshes[i]];
      const auto base = std::uint32_t(all.vertices.size());
      for (unsigned v = 0; v < m.mNumVertices; ++v) {
        const aiVector3D p = to_world * m.mVertices[v];
        all.vertices.emplace_back(p.x * mm, p.y * mm, p.z * mm);
      }
      for (unsigned f = 0; f < m.mNumFaces; ++f)
        all.triangles.push_back({base + m.mFaces[f].mIndices[0], base + m.mFaces[f].mIndices[1], base + m.mFaces[f].mIndices[2]});
    }
    aiColor4D c(0.7f, 0.7f, 0.7f, 1);
    s.mMaterials[s.mMeshes[n.mMeshes[0]]->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c);
    out.push_back({all.triangle_count(), all.vertices.size(), bounding_box(all), geom::Vec3(c.r, c.g, c.b)});
  }
  for (unsigned i = 0; i < n.mNumChildren; ++i) collect(s, *n.mChildren[i], to_world, mm, out);
}

std::vector<Before> read_by_assimp(const std::filesystem::path& path, MeshFormat f) {
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS);
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_RemoveComponent | aiProcess_Triangulate |
                                                              aiProcess_JoinIdenticalVertices);
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  std::vector<Before> out;
  if (!scene) return out;
  const bool gltf = f == MeshFormat::glb;
  const aiMatrix4x4 to_model = gltf ? aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1) : aiMatrix4x4();
  collect(*scene, *scene->mRootNode, to_model, gltf ? 1000.0 : 1.0, out);
  return out;
}

class ReadBackAsBefore : public ScratchDir, public ::testing::WithParamInterface<MeshFormat> {};

TEST_P(ReadBackAsBefore, PartsCountsBoxesColoursAndNames) {
  const auto parts = three_parts();
  const auto f = GetParam();
  for (const bool assembly : {true, false}) {
    SCOPED_TRACE(assembly ? "assembly" : "one part");
    const std::span<const core::Part> written = assembly ? std::span(parts) : std::span(parts).first(1);
    const auto path = dir / ((assembly ? "assembly" : "cube-1") + std::string(export_::extension(f)));
    export_::write_mesh(written, path, f);
    auto before = read_by_assimp(path, f);
    const auto now = export_::import_parts(path);
    // A format that keeps no parts is read as one: assimp gives an ASCII STL's solids apart (one
    // per part, as written), screwmesh's reader one part of them all, named after the file.
    if (!export_::keeps_parts(f) && before.size() > 1) {
      Before all = before.front();
      for (std::size_t i = 1; i < before.size(); ++i) {
        all.triangles += before[i].triangles, all.vertices += before[i].vertices;
        all.box.lo = all.box.lo.cwiseMin(before[i].box.lo), all.box.hi = all.box.hi.cwiseMax(before[i].box.hi);
      }
      before = {all};
    }
    ASSERT_EQ(now.size(), before.size());
    for (std::size_t i = 0; i < now.size(); ++i) {
      SCOPED_TRACE(now[i].name);
      EXPECT_EQ(now[i].mesh.triangle_count(), before[i].triangles);
      EXPECT_EQ(now[i].mesh.vertices.size(), before[i].vertices);
      EXPECT_LT(box_distance(bounding_box(now[i].mesh), before[i].box), 1e-4);  // assimp transformed in float
      if (export_::keeps_parts(f)) {
        EXPECT_EQ(now[i].name, written[i].name);
        EXPECT_LT((now[i].color - before[i].colour).cwiseAbs().maxCoeff(), 1e-6);
      } else {
        EXPECT_EQ(now[i].name, path.stem().string());
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, ReadBackAsBefore, ::testing::ValuesIn(export_::all_formats()), [](const auto& info) {
  std::string n(export_::format_name(info.param));
  std::replace(n.begin(), n.end(), '-', '_');
  return n == "3mf" ? std::string("threemf") : n;
});

}  // namespace
}  // namespace screwmesh::test
