#include "assimp_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <assimp/material.h>

#include "float_precision.h"

namespace screwmesh::io {
namespace {

using geom::Vec3;

aiVector3D to_ai(const Vec3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

void set_face(aiFace& face, unsigned a, unsigned b, unsigned c) {
  face.mNumIndices = 3;
  face.mIndices = new unsigned[3]{a, b, c};
}

void fill_facet(const geom::TriangleMesh& m, double scale, aiMesh& out) {
  const auto nt = unsigned(m.triangles.size());
  out.mNumVertices = 3 * nt;
  out.mVertices = new aiVector3D[3 * nt];
  out.mNormals = new aiVector3D[3 * nt];
  out.mNumFaces = nt;
  out.mFaces = new aiFace[nt];
  for (unsigned t = 0; t < nt; ++t) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = stored_as_float(m.vertices[m.triangles[t][k]], scale);
    const aiVector3D n = to_ai((p[1] - p[0]).cross(p[2] - p[0]).normalized());
    for (unsigned k = 0; k < 3; ++k) {
      out.mVertices[3 * t + k] = to_ai(p[k]);
      out.mNormals[3 * t + k] = n;
    }
    set_face(out.mFaces[t], 3 * t, 3 * t + 1, 3 * t + 2);
  }
}

// Angle-weighted vertex normals over the faces around a vertex that lie within the crease angle
// of the corner's own face; corners that gather the same faces share one output vertex.
void fill_crease(const geom::TriangleMesh& m, double scale, aiMesh& out) {
  const double cos_crease = std::cos(30.0 * std::numbers::pi / 180.0);
  const std::size_t nv = m.vertices.size(), nt = m.triangles.size();
  std::vector<Vec3> face_n(nt);
  std::vector<std::array<double, 3>> corner_angle(nt);
  std::vector<std::uint32_t> start(nv + 1, 0), incident(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = stored_as_float(m.vertices[m.triangles[t][k]], scale);
    face_n[t] = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      corner_angle[t][k] = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      ++start[m.triangles[t][k] + 1];
    }
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) incident[fill[m.triangles[t][k]]++] = std::uint32_t(3 * t + k);

  std::vector<aiVector3D> pos, nrm;
  std::vector<std::vector<std::pair<aiVector3D, unsigned>>> made(nv);  // per vertex: (normal, index)
  out.mNumFaces = unsigned(nt);
  out.mFaces = new aiFace[nt];
  for (std::size_t t = 0; t < nt; ++t) {
    unsigned idx[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.triangles[t][k];
      Vec3 sum = Vec3::Zero();
      for (std::uint32_t c = start[v]; c < start[v + 1]; ++c) {
        const std::uint32_t s = incident[c] / 3;
        if (face_n[s].dot(face_n[t]) >= cos_crease) sum += corner_angle[s][incident[c] % 3] * face_n[s];
      }
      const aiVector3D n = to_ai(sum.normalized());
      unsigned found = ~0u;
      for (const auto& [normal, i] : made[v])
        if (normal == n) found = i;
      if (found == ~0u) {
        found = unsigned(pos.size());
        pos.push_back(to_ai(stored_as_float(m.vertices[v], scale)));
        nrm.push_back(n);
        made[v].emplace_back(n, found);
      }
      idx[k] = found;
    }
    set_face(out.mFaces[t], idx[0], idx[1], idx[2]);
  }
  out.mNumVertices = unsigned(pos.size());
  out.mVertices = new aiVector3D[pos.size()];
  out.mNormals = new aiVector3D[pos.size()];
  std::copy(pos.begin(), pos.end(), out.mVertices);
  std::copy(nrm.begin(), nrm.end(), out.mNormals);
}

aiMaterial* make_material(const geom::Part& part) {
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

std::unique_ptr<aiScene> make_assimp_scene(std::span<const geom::Part> parts, const std::string& root_name,
                                           NormalStyle normals, double units_per_mm) {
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
    if (normals == NormalStyle::facet) fill_facet(parts[i].mesh, units_per_mm, *mesh);
    else fill_crease(parts[i].mesh, units_per_mm, *mesh);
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
  if (normals == NormalStyle::crease && shared) scene->mFlags |= AI_SCENE_FLAGS_NON_VERBOSE_FORMAT;
  return scene;
}

}  // namespace screwmesh::io
