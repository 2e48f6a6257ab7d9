#include "glb_builder.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "float_precision.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {

static_assert(std::endian::native == std::endian::little, "glb is little-endian: add byte swapping");

namespace {

// A number that parses back to exactly x, in its shortest form.
void put_number(std::string& out, double x) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

// A string literal; UTF-8 passes through, quotes, backslashes and control characters escaped.
void put_quoted(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04x", unsigned(static_cast<unsigned char>(c)));
      out += u;
    } else {
      out += c;
    }
  }
  out += '"';
}

void put(std::string& out, const GlbJson& j) {
  switch (j.type()) {
    case GlbJson::value_t::object: {
      out += '{';
      bool first = true;
      for (const auto& [key, value] : j.items()) {
        if (!first) out += ',';
        first = false;
        put_quoted(out, key);
        out += ':';
        put(out, value);
      }
      out += '}';
      return;
    }
    case GlbJson::value_t::array:
      out += '[';
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (i) out += ',';
        put(out, j[i]);
      }
      out += ']';
      return;
    case GlbJson::value_t::string: put_quoted(out, j.get_ref<const std::string&>()); return;
    case GlbJson::value_t::number_float: put_number(out, j.get<double>()); return;
    default: out += j.dump(); return;  // integers, booleans, null: nlohmann's text is the shortest
  }
}

// A JSON array of n floats.
GlbJson numbers(const float* values, std::size_t n) { return GlbJson(std::vector<float>(values, values + n)); }

}  // namespace

std::string glb_dump(const GlbJson& j) {
  std::string out;
  put(out, j);
  return out;
}

int GlbBuffers::view(const void* data, std::size_t size, int target) {
  const std::size_t offset = bin_.size();
  bin_.append(static_cast<const char*>(data), size);
  bin_.resize((bin_.size() + 3) & ~std::size_t(3), '\0');
  GlbJson v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
  if (target) v["target"] = target;
  views_.push_back(std::move(v));
  return int(views_.size()) - 1;
}

int GlbBuffers::accessor(int view, int component, std::size_t count, const char* type, const GlbJson& extra) {
  GlbJson a = {{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
  for (const auto& [key, value] : extra.items()) a[key] = value;
  accessors_.push_back(std::move(a));
  return int(accessors_.size()) - 1;
}

void GlbBuffers::add_members(GlbJson& gltf) const {
  gltf["buffers"] = GlbJson::array({{{"byteLength", bin_.size()}}});
  gltf["bufferViews"] = views_;
  gltf["accessors"] = accessors_;
}

// No NORMAL: glTF readers then compute flat normals (glTF 2.0, "Meshes": "client implementations
// MUST calculate flat normals"), the facets' own; a NORMAL attribute would need a vertex split at
// every crease, which opens the solid as readers see it (Blender: one piece per smooth patch).
GlbJson glb_primitive(const core::TriangleMesh& mesh, int material, GlbBuffers& b) {
  std::vector<std::array<float, 3>> positions;
  positions.reserve(mesh.vertices.size());
  for (const geom::Vec3& v : mesh.vertices) {
    const geom::Vec3 p = stored_as_float(v, kGlbMetresPerMillimetre);
    positions.push_back({float(p.x()), float(p.y()), float(p.z())});
  }
  std::array<float, 3> lo = positions.front(), hi = lo;
  for (const auto& p : positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const std::size_t nv = positions.size(), ni = 3 * mesh.triangles.size();
  const int position = b.accessor(b.view(positions.data(), 12 * nv, kGlbArrayBuffer), kGlbFloat, nv, "VEC3",
                                  {{"min", numbers(lo.data(), 3)}, {"max", numbers(hi.data(), 3)}});
  int indices = 0;
  if (nv < 0xFFFF) {  // glTF forbids the type's largest value as an index (primitive restart)
    std::vector<std::uint16_t> small;
    small.reserve(ni);
    for (const auto& t : mesh.triangles)
      for (std::uint32_t i : t) small.push_back(std::uint16_t(i));
    indices = b.accessor(b.view(small.data(), 2 * ni, kGlbElementArrayBuffer), kGlbUnsignedShort, ni, "SCALAR");
  } else {
    indices =
        b.accessor(b.view(mesh.triangles.data(), 4 * ni, kGlbElementArrayBuffer), kGlbUnsignedInt, ni, "SCALAR");
  }
  return {{"attributes", {{"POSITION", position}}}, {"indices", indices}, {"material", material}, {"mode", 4}};
}

GlbJson glb_material(const core::Part& part) {
  const GlbJson color = {part.color.x(), part.color.y(), part.color.z(), 1};
  return {{"name", part.name},
          {"pbrMetallicRoughness", {{"baseColorFactor", color}, {"metallicFactor", 0}, {"roughnessFactor", 0.5}}}};
}

GlbJson glb_document(const std::string& root, const float* translation, const GlbScene& scene, const GlbBuffers& b) {
  const double half = std::sqrt(0.5);  // −90° about +X carries the model's +Z (up) to glTF's +Y
  GlbJson root_node = {{"name", root}, {"rotation", {-half, 0, 0, half}}};
  if (translation) root_node["translation"] = numbers(translation, 3);
  GlbJson children = GlbJson::array();
  for (std::size_t i = 1; i <= scene.nodes.size(); ++i) children.push_back(i);
  root_node["children"] = std::move(children);
  GlbJson nodes = GlbJson::array({std::move(root_node)});
  for (const GlbJson& n : scene.nodes) nodes.push_back(n);
  GlbJson gltf = {{"asset", {{"version", "2.0"}, {"generator", "screwmesh"}}},
                  {"scene", 0},
                  {"scenes", GlbJson::array({{{"nodes", GlbJson::array({0})}}})},
                  {"nodes", std::move(nodes)},
                  {"meshes", scene.meshes},
                  {"materials", scene.materials}};
  for (const auto& [key, value] : scene.extra.items()) gltf[key] = value;
  b.add_members(gltf);
  return gltf;
}

namespace {
void put_u32(std::string& out, std::uint32_t x) { out.append(reinterpret_cast<const char*>(&x), 4); }
}  // namespace

void write_glb_container(std::string json, const std::string& bin, const std::filesystem::path& file,
                         const std::filesystem::path& shown) {
  json.resize((json.size() + 3) & ~std::size_t(3), ' ');  // chunks are 4-byte aligned; JSON pads with spaces
  const std::size_t total = 12 + 8 + json.size() + 8 + bin.size();
  if (total > 0xFFFFFFFFu) throw core::OutputError(shown.string() + ": too large for a glb (4 GiB)");
  std::string header;
  put_u32(header, 0x46546C67u);  // "glTF"
  put_u32(header, 2);
  put_u32(header, std::uint32_t(total));
  put_u32(header, std::uint32_t(json.size()));
  put_u32(header, 0x4E4F534Au);  // "JSON"
  std::string bin_header;
  put_u32(bin_header, std::uint32_t(bin.size()));
  put_u32(bin_header, 0x004E4942u);  // "BIN\0"

  std::unique_ptr<std::FILE, decltype(&std::fclose)> out(std::fopen(file.c_str(), "wb"), &std::fclose);
  const auto put = [&](const std::string& s) { return std::fwrite(s.data(), 1, s.size(), out.get()) == s.size(); };
  if (!out || !put(header) || !put(json) || !put(bin_header) || !put(bin))
    throw core::OutputError(shown.string() + ": " + std::strerror(errno));
  if (std::fclose(out.release()) != 0) throw core::OutputError(shown.string() + ": " + std::strerror(errno));
}

}  // namespace screwmesh::export_
