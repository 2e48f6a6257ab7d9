#include "read_glb.h"

#include <cmath>
#include <cstring>

#include "gltf_accessor.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

using nlohmann::json;

struct Glb {
  json doc;
  std::string_view bin;
};

std::uint32_t u32_at(std::string_view bytes, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

// The JSON and BIN chunks, their lengths checked against the file's before anything is copied.
Glb split_chunks(std::string_view bytes, const std::string& where) {
  if (bytes.size() < 20 || u32_at(bytes, 0) != 0x46546C67u) throw core::InputError(where, "not a glb file: no 'glTF' header");
  if (u32_at(bytes, 4) != 2) throw core::InputError(where, "glb version " + std::to_string(u32_at(bytes, 4)) + " (only 2 is read)");
  const std::uint64_t length = u32_at(bytes, 8);
  if (length > bytes.size() || length < 20)
    throw core::InputError(where, "glb header length " + std::to_string(length) + " but the file has " + std::to_string(bytes.size()) + " bytes");
  const std::uint64_t json_length = u32_at(bytes, 12);
  if (u32_at(bytes, 16) != 0x4E4F534Au) throw core::InputError(where, "glb: the first chunk is not JSON");
  if (json_length > length - 20)
    throw core::InputError(where, "glb JSON chunk length " + std::to_string(json_length) + " beyond the file's " + std::to_string(length) + " bytes");
  Glb g;
  g.doc = json::parse(bytes.substr(20, json_length), nullptr, false);
  if (g.doc.is_discarded() || !g.doc.is_object()) throw core::InputError(where, "glb: the JSON chunk is not a JSON object");
  const std::uint64_t bin_at = 20 + ((json_length + 3) & ~std::uint64_t(3));
  if (bin_at + 8 <= length && u32_at(bytes, bin_at + 4) == 0x004E4942u) {
    const std::uint64_t bin_length = u32_at(bytes, bin_at);
    if (bin_length > length - bin_at - 8)
      throw core::InputError(where, "glb BIN chunk length " + std::to_string(bin_length) + " beyond the file");
    g.bin = bytes.substr(bin_at + 8, bin_length);
  }
  return g;
}

double number(const json& j, const char* what, const std::string& where) {
  if (!j.is_number()) throw core::InputError(where, std::string("glTF node ") + what + ": not a number");
  return j.get<double>();
}

// The node's local transform: its matrix (column-major), else T · R · S.
geom::Mat4 local_transform(const json& node, const std::string& where) {
  geom::Mat4 m = geom::Mat4::Identity();
  if (const auto it = node.find("matrix"); it != node.end()) {
    if (!it->is_array() || it->size() != 16) throw core::InputError(where, "glTF node matrix: not 16 numbers");
    for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = number((*it)[std::size_t(i)], "matrix", where);
    return m;
  }
  auto vec = [&](const char* key, std::size_t n, std::array<double, 4> fallback) {
    const auto it = node.find(key);
    if (it == node.end()) return fallback;
    if (!it->is_array() || it->size() != n) throw core::InputError(where, std::string("glTF node ") + key + ": not " + std::to_string(n) + " numbers");
    for (std::size_t i = 0; i < n; ++i) fallback[i] = number((*it)[i], key, where);
    return fallback;
  };
  const auto t = vec("translation", 3, {0, 0, 0, 0}), r = vec("rotation", 4, {0, 0, 0, 1}), s = vec("scale", 3, {1, 1, 1, 0});
  Eigen::Quaterniond q(r[3], r[0], r[1], r[2]);
  if (!(q.norm() > 0 && std::isfinite(q.norm()))) throw core::InputError(where, "glTF node rotation: not a rotation");
  m.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix() * geom::Vec3(s[0], s[1], s[2]).asDiagonal();
  m.topRightCorner<3, 1>() = geom::Vec3(t[0], t[1], t[2]);
  return m;
}

geom::Vec3 base_colour(const json& doc, const json& mesh, const std::string& where) {
  const json& primitive = mesh["primitives"][0];
  if (!primitive.contains("material")) return core::Part{}.color;
  const std::uint64_t m = gltf_natural(primitive["material"], "primitive material", where);
  if (!doc.contains("materials") || m >= doc["materials"].size()) throw core::InputError(where, "glTF material " + std::to_string(m) + " does not exist");
  const json& pbr = doc["materials"][m].value("pbrMetallicRoughness", json::object());
  const json factor = pbr.value("baseColorFactor", json::array({1.0, 1.0, 1.0, 1.0}));
  if (!factor.is_array() || factor.size() != 4) throw core::InputError(where, "glTF material " + std::to_string(m) + ": baseColorFactor is not 4 numbers");
  return geom::Vec3(number(factor[0], "colour", where), number(factor[1], "colour", where), number(factor[2], "colour", where));
}

// Appends primitive p's triangles, positions carried by to_model (model millimetres).
void append_primitive(const Glb& g, const json& p, const geom::Mat4& to_model, const ReadLimits& limits,
                      core::TriangleMesh& mesh, std::size_t& triangles, const std::string& where) {
  const std::uint64_t mode = p.contains("mode") ? gltf_natural(p["mode"], "primitive mode", where) : 4;
  if (mode < 4 || mode > 6) return;  // points and lines
  const GltfAccessor pos = gltf_accessor(g.doc, g.bin, gltf_natural(p.at("attributes").at("POSITION"), "POSITION", where), "VEC3", true, where);
  GltfAccessor idx;
  if (p.contains("indices")) idx = gltf_accessor(g.doc, g.bin, gltf_natural(p["indices"], "indices", where), "SCALAR", false, where);
  const std::uint64_t n = p.contains("indices") ? idx.count : pos.count;
  const std::uint64_t tris = mode == 4 ? n / 3 : n >= 3 ? n - 2 : 0;
  check_budget(triangles, tris, limits.triangles, "triangles", where);
  check_budget(mesh.vertices.size(), pos.count, limits.vertices, "vertices", where);
  const auto base = std::uint32_t(mesh.vertices.size());
  for (std::uint64_t i = 0; i < pos.count; ++i) {
    const geom::Vec3 v = (to_model * Eigen::Vector4d(pos.value(i, 0), pos.value(i, 1), pos.value(i, 2), 1)).head<3>();
    if (!v.allFinite()) throw core::InputError(where, "glTF accessor of POSITION: vertex " + std::to_string(i) + " not finite");
    mesh.vertices.push_back(v);
  }
  auto index = [&](std::uint64_t i) {
    const double v = p.contains("indices") ? idx.value(i, 0) : double(i);
    if (v >= double(pos.count))
      throw core::InputError(where, "glTF indices: index " + std::to_string(std::uint64_t(v)) + " out of range [0, " + std::to_string(pos.count) + ")");
    return base + std::uint32_t(v);
  };
  for (std::uint64_t t = 0; t < tris; ++t) {
    std::array<std::uint32_t, 3> tri = mode == 4 ? std::array{index(3 * t), index(3 * t + 1), index(3 * t + 2)}
                                       : mode == 5 ? (t % 2 ? std::array{index(t + 1), index(t), index(t + 2)}
                                                            : std::array{index(t), index(t + 1), index(t + 2)})
                                                   : std::array{index(0), index(t + 1), index(t + 2)};
    mesh.triangles.push_back(tri);
  }
  triangles += tris;
}

std::vector<std::uint64_t> roots(const json& doc, std::size_t nodes, const std::string& where) {
  std::vector<std::uint64_t> out;
  if (doc.contains("scenes") && doc["scenes"].is_array() && !doc["scenes"].empty()) {
    const std::uint64_t s = doc.contains("scene") ? gltf_natural(doc["scene"], "scene", where) : 0;
    if (s >= doc["scenes"].size()) throw core::InputError(where, "glTF scene " + std::to_string(s) + " does not exist");
    for (const json& n : doc["scenes"][s].value("nodes", json::array())) out.push_back(gltf_natural(n, "scene node", where));
    return out;
  }
  std::vector<bool> is_child(nodes, false);
  for (std::size_t i = 0; i < nodes; ++i)
    for (const json& c : doc["nodes"][i].value("children", json::array()))
      if (const std::uint64_t k = gltf_natural(c, "node child", where); k < nodes) is_child[k] = true;
  for (std::size_t i = 0; i < nodes; ++i)
    if (!is_child[i]) out.push_back(i);
  return out;
}

}  // namespace

std::vector<core::Part> read_glb(std::string_view bytes, const std::string& where, const ReadLimits& limits) {
  try {
    const Glb g = split_chunks(bytes, where);
    const json nodes = g.doc.value("nodes", json::array());
    const json meshes = g.doc.value("meshes", json::array());
    geom::Mat4 to_model = geom::Mat4::Zero();  // metres to mm, +Y up back to +Z up
    to_model(0, 0) = 1000, to_model(1, 2) = -1000, to_model(2, 1) = 1000, to_model(3, 3) = 1;
    std::vector<std::pair<std::uint64_t, geom::Mat4>> stack;
    const std::vector<std::uint64_t> first = roots(g.doc, nodes.size(), where);
    for (auto r = first.rbegin(); r != first.rend(); ++r) stack.emplace_back(*r, to_model);  // depth first, in order
    std::vector<bool> seen(nodes.size(), false);
    std::vector<core::Part> parts;
    std::size_t triangles = 0, vertices = 0;
    while (!stack.empty()) {
      const auto [n, parent] = stack.back();
      stack.pop_back();
      if (n >= nodes.size()) throw core::InputError(where, "glTF node " + std::to_string(n) + " does not exist");
      if (seen[n]) throw core::InputError(where, "glTF node " + std::to_string(n) + " is reached twice (its tree loops or it has two parents)");
      seen[n] = true;
      const json& node = nodes[n];
      const geom::Mat4 world = parent * local_transform(node, where);
      const json children = node.value("children", json::array());
      for (auto c = children.rbegin(); c != children.rend(); ++c) stack.emplace_back(gltf_natural(*c, "node child", where), world);
      if (!node.contains("mesh")) continue;
      const std::uint64_t m = gltf_natural(node["mesh"], "node mesh", where);
      if (m >= meshes.size() || !meshes[m].contains("primitives") || !meshes[m]["primitives"].is_array() || meshes[m]["primitives"].empty())
        throw core::InputError(where, "glTF mesh " + std::to_string(m) + " does not exist or has no primitive");
      core::Part part;
      part.name = node.value("name", meshes[m].value("name", "node " + std::to_string(n)));
      part.color = base_colour(g.doc, meshes[m], where);
      part.mesh.vertices.reserve(0);
      for (const json& p : meshes[m]["primitives"]) append_primitive(g, p, world, limits, part.mesh, triangles, where);
      check_budget(vertices, part.mesh.vertices.size(), limits.vertices, "vertices", where);
      vertices += part.mesh.vertices.size();
      if (!part.mesh.empty()) parts.push_back(std::move(part));
    }
    return parts;
  } catch (const json::exception& e) {
    throw core::InputError(where, std::string("glTF JSON: ") + e.what());
  }
}

}  // namespace screwmesh::export_
