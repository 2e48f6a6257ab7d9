#include "screwmesh/export/import_mesh.h"

#include <algorithm>
#include <cctype>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "millimetres_per_3mf_unit.h"
#include "screwmesh/export/mesh_format.h"
#include "screwmesh/geom/input_error.h"

namespace screwmesh::io {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::ranges::transform(ext, ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

bool holds_one_nameless_mesh(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".stl" || ext == ".ply";
}

// "PREFIX<digits>" with at least one digit.
bool is_numbered(std::string_view s, std::string_view prefix) {
  return s.size() > prefix.size() && s.starts_with(prefix) &&
         std::all_of(s.begin() + std::ptrdiff_t(prefix.size()), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// assimp 5.2's 3MF reader drops the object's name (node "Object_<id>", mesh "<id>") but keeps its
// base material's, as "id<group>_<name>"; write_3mf names each part's material after the part.
std::string name_of_3mf_part(const aiScene& scene, const aiNode& node, const aiMesh& mesh) {
  const std::string node_name = node.mName.C_Str();
  aiString material;
  if (!is_numbered(node_name, "Object_") || mesh.mMaterialIndex >= scene.mNumMaterials ||
      scene.mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_NAME, material) != AI_SUCCESS)
    return node_name;
  const std::string m = material.C_Str();
  const auto underscore = m.find('_');
  if (underscore == std::string::npos || !is_numbered(std::string_view(m).substr(0, underscore), "id"))
    return node_name;
  return m.substr(underscore + 1);
}

geom::Vec3 diffuse_colour(const aiScene& scene, const aiMesh& mesh) {
  aiColor4D c;
  if (mesh.mMaterialIndex < scene.mNumMaterials &&
      scene.mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
    return geom::Vec3(c.r, c.g, c.b);
  return geom::Part{}.color;
}

// Appends the triangles of mesh, its vertices carried by `to_world` and scaled to millimetres.
void append(const aiMesh& mesh, const aiMatrix4x4& to_world, double mm_per_unit,
            geom::TriangleMesh& out) {
  const auto base = std::uint32_t(out.vertices.size());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D p = to_world * mesh.mVertices[v];
    out.vertices.emplace_back(p.x * mm_per_unit, p.y * mm_per_unit, p.z * mm_per_unit);
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines left by SortByPType
    out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
  }
}

struct ReadContext {
  double mm_per_unit;
  bool is_3mf;
};

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const ReadContext& ctx,
             std::vector<geom::Part>& parts) {
  const aiMatrix4x4 to_world = parent * node.mTransformation;
  if (node.mNumMeshes > 0) {
    geom::Part part;
    const aiMesh& first = *scene.mMeshes[node.mMeshes[0]];
    part.name = ctx.is_3mf ? name_of_3mf_part(scene, node, first)
                : node.mName.length > 0 ? node.mName.C_Str() : first.mName.C_Str();
    part.color = diffuse_colour(scene, first);
    for (unsigned i = 0; i < node.mNumMeshes; ++i)
      append(*scene.mMeshes[node.mMeshes[i]], to_world, ctx.mm_per_unit, part.mesh);
    if (!part.mesh.empty()) parts.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collect(scene, *node.mChildren[c], to_world, ctx, parts);
}

}  // namespace

std::vector<geom::Part> import_parts(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw geom::InputError(where, "no such file");

  Assimp::Importer importer;
  // Welding compares every vertex component: normals (and texture coordinates, colours) must go
  // first, or an unindexed STL keeps three vertices per corner and a closed solid reads back open.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      where, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_SortByPType |
                 aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw geom::InputError(where, std::string("cannot read mesh file: ") + importer.GetErrorString());

  std::vector<geom::Part> parts;
  // assimp hands back the file's numbers: glTF's are metres by the glTF specification, a 3MF's in
  // the unit its <model> element names.
  const bool is_3mf = lower_extension(path) == ".3mf";
  const ReadContext ctx{is_3mf ? millimetres_per_3mf_unit(path) : 1.0 / file_units_per_millimetre(path), is_3mf};
  // glTF is +Y up (the writer turns the model's +Z up to it on the root node): turn it back,
  // (x, y, z) → (x, −z, y), so that a part reads back where it was made.
  const std::string ext = lower_extension(path);
  const aiMatrix4x4 to_model = ext == ".glb" || ext == ".gltf"
                                   ? aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1)
                                   : aiMatrix4x4();
  collect(*scene, *scene->mRootNode, to_model, ctx, parts);
  if (parts.empty()) throw geom::InputError(where, "the file holds no triangle");
  if (parts.size() == 1 && holds_one_nameless_mesh(path)) parts.front().name = path.stem().string();
  return parts;
}

geom::TriangleMesh import_mesh(const std::filesystem::path& path) {
  geom::TriangleMesh all;
  for (const geom::Part& part : import_parts(path)) {
    const auto base = std::uint32_t(all.vertices.size());
    all.vertices.insert(all.vertices.end(), part.mesh.vertices.begin(), part.mesh.vertices.end());
    for (const auto& t : part.mesh.triangles) all.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
  return all;
}

}  // namespace screwmesh::io
