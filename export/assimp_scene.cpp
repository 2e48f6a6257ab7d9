#include "assimp_scene.h"

#include <algorithm>
#include <vector>

#include <assimp/material.h>

#include "crease_vertices.h"
#include "float_precision.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

void set_face(aiFace& face, unsigned a, unsigned b, unsigned c) {
  face.mNumIndices = 3;
  face.mIndices = new unsigned[3]{a, b, c};
}

// One output vertex per position and normal (crease_vertices.h).
void fill_crease(const core::TriangleMesh& m, double scale, aiMesh& out) {
  const CreaseVertices cv = crease_vertices(m, scale);
  const auto nv = unsigned(cv.positions.size()), nt = unsigned(cv.triangles.size());
  out.mNumVertices = nv;
  out.mVertices = new aiVector3D[nv];
  out.mNormals = new aiVector3D[nv];
  for (unsigned v = 0; v < nv; ++v) {
    out.mVertices[v] = aiVector3D(cv.positions[v][0], cv.positions[v][1], cv.positions[v][2]);
    out.mNormals[v] = aiVector3D(cv.normals[v][0], cv.normals[v][1], cv.normals[v][2]);
  }
  out.mNumFaces = nt;
  out.mFaces = new aiFace[nt];
  for (unsigned t = 0; t < nt; ++t) set_face(out.mFaces[t], cv.triangles[t][0], cv.triangles[t][1], cv.triangles[t][2]);
}

aiMaterial* make_material(const core::Part& part) {
  auto* mat = new aiMaterial;
  const aiString name(part.name);
  mat->AddProperty(&name, AI_MATKEY_NAME);
  const aiColor4D colour(float(part.color.x()), float(part.color.y()), float(part.color.z()), 1.0f);
  mat->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  mat->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  // Only float properties: a double-typed property trips the glb2 writer's rapidjson assertion
  // (assimp issue 4727). A printed part is a dielectric; glTF's default metallic is 1.
  const float metallic = 0.0f, roughness = 0.5f;
  mat->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
  mat->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
  return mat;
}

}  // namespace

std::unique_ptr<aiScene> make_assimp_scene(std::span<const core::Part> parts, const std::string& root_name,
                                           double units_per_mm) {
  auto scene = std::make_unique<aiScene>();
  const auto n = unsigned(parts.size());
  scene->mRootNode = new aiNode(root_name);
  scene->mRootNode->mNumChildren = n;
  scene->mRootNode->mChildren = new aiNode*[n];
  scene->mNumMeshes = scene->mNumMaterials = n;
  scene->mMeshes = new aiMesh*[n];
  scene->mMaterials = new aiMaterial*[n];
  for (unsigned i = 0; i < n; ++i) {
    auto* mesh = new aiMesh;
    scene->mMeshes[i] = mesh;
    mesh->mName = aiString(parts[i].name);
    mesh->mMaterialIndex = i;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    fill_crease(parts[i].mesh, units_per_mm, *mesh);
    scene->mMaterials[i] = make_material(parts[i]);
    auto* node = new aiNode(parts[i].name);
    node->mParent = scene->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{i};
    scene->mRootNode->mChildren[i] = node;
  }
  // Shared vertices: tell the writers so that their own steps re-weld correctly. Only when some
  // corner is shared: assimp's exporter trusts a scene without sharing to be verbose already and
  // skips MakeVerboseFormat, and then the OBJ writer's normal step throws on the flag (a
  // tetrahedron, one triangle a face, failed so).
  const bool shared = std::any_of(scene->mMeshes, scene->mMeshes + n, [](const aiMesh* m) {
    return m->mNumVertices < 3 * m->mNumFaces;
  });
  if (shared) scene->mFlags |= AI_SCENE_FLAGS_NON_VERBOSE_FORMAT;
  return scene;
}

}  // namespace screwmesh::export_
