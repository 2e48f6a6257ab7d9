#include "write_glb.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "float_precision.h"
#include "screwmesh/export/export_error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

static_assert(std::endian::native == std::endian::little, "glb is little-endian: add byte swapping");

constexpr double kMetresPerMillimetre = 1e-3;
// glTF's numbers for buffer targets and component types.
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;

// A JSON number that parses back to exactly x (shortest round-trip form).
std::string number(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

// A JSON string literal; UTF-8 passes through, quotes, backslashes and control characters escaped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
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
  return out + "\"";
}

std::string vec3(const std::array<float, 3>& v) {
  std::string out = "[";
  for (int k = 0; k < 3; ++k) {
    if (k) out += ',';
    out += number(v[k]);
  }
  return out + "]";
}

// The binary chunk and the JSON arrays that describe it.
class Buffers {
 public:
  // Appends bytes as one buffer view (4-byte aligned, as every accessor here needs); its index.
  int view(const void* data, std::size_t size, int target) {
    const std::size_t offset = bin_.size();
    bin_.append(static_cast<const char*>(data), size);
    bin_.resize((bin_.size() + 3) & ~std::size_t(3), '\0');
    views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" +
                     std::to_string(size) + ",\"target\":" + std::to_string(target) + "}");
    return int(views_.size()) - 1;
  }
  // One accessor over a whole view; `extra` holds further members (",\"min\":...").
  int accessor(int view, int component, std::size_t count, const char* type, const std::string& extra = "") {
    accessors_.push_back("{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" +
                         std::to_string(component) + ",\"count\":" + std::to_string(count) + ",\"type\":\"" +
                         type + "\"" + extra + "}");
    return int(accessors_.size()) - 1;
  }
  const std::string& bin() const { return bin_; }
  std::string json_members() const {
    return "\"buffers\":[{\"byteLength\":" + std::to_string(bin_.size()) + "}],\"bufferViews\":" + list(views_) +
           ",\"accessors\":" + list(accessors_);
  }
  static std::string list(const std::vector<std::string>& items) {
    std::string out = "[";
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i) out += ',';
      out += items[i];
    }
    return out + "]";
  }

 private:
  std::string bin_;
  std::vector<std::string> views_, accessors_;
};

// The primitive of one part: POSITION (with the bounds glTF requires) and indices, one vertex per
// position. No NORMAL: glTF readers then compute flat normals (glTF 2.0, "Meshes": "client
// implementations MUST calculate flat normals"), the facets' own; a NORMAL attribute would need a
// vertex split at every crease, which opens the solid as readers see it (Blender: one piece per
// smooth patch).
std::string primitive(const core::TriangleMesh& mesh, int material, Buffers& b) {
  std::vector<std::array<float, 3>> positions;
  positions.reserve(mesh.vertices.size());
  for (const geom::Vec3& v : mesh.vertices) {
    const geom::Vec3 p = stored_as_float(v, kMetresPerMillimetre);
    positions.push_back({float(p.x()), float(p.y()), float(p.z())});
  }
  std::array<float, 3> lo = positions.front(), hi = lo;
  for (const auto& p : positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const std::size_t nv = positions.size(), ni = 3 * mesh.triangles.size();
  const int position = b.accessor(b.view(positions.data(), 12 * nv, kArrayBuffer), kFloat, nv, "VEC3",
                                  ",\"min\":" + vec3(lo) + ",\"max\":" + vec3(hi));
  int indices = 0;
  if (nv < 0xFFFF) {  // glTF forbids the type's largest value as an index (primitive restart)
    std::vector<std::uint16_t> small;
    small.reserve(ni);
    for (const auto& t : mesh.triangles)
      for (std::uint32_t i : t) small.push_back(std::uint16_t(i));
    indices = b.accessor(b.view(small.data(), 2 * ni, kElementArrayBuffer), kUnsignedShort, ni, "SCALAR");
  } else {
    indices = b.accessor(b.view(mesh.triangles.data(), 4 * ni, kElementArrayBuffer), kUnsignedInt, ni, "SCALAR");
  }
  return "{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"indices\":" + std::to_string(indices) +
         ",\"material\":" + std::to_string(material) + ",\"mode\":4}";
}

// A printed part is a dielectric (glTF's default metallic factor is 1).
std::string material(const core::Part& part) {
  return "{\"name\":" + quoted(part.name) + ",\"pbrMetallicRoughness\":{\"baseColorFactor\":[" +
         number(part.color.x()) + "," + number(part.color.y()) + "," + number(part.color.z()) +
         ",1],\"metallicFactor\":0,\"roughnessFactor\":0.5}}";
}

std::string gltf_json(std::span<const core::Part> parts, const std::string& root_name, Buffers& b) {
  std::vector<std::string> nodes, meshes, materials;
  std::string children;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string id = std::to_string(i);
    materials.push_back(material(parts[i]));
    meshes.push_back("{\"name\":" + quoted(parts[i].name) + ",\"primitives\":[" +
                     primitive(parts[i].mesh, int(i), b) + "]}");
    nodes.push_back("{\"name\":" + quoted(parts[i].name) + ",\"mesh\":" + id + "}");
    if (i) children += ',';
    children += std::to_string(i + 1);
  }
  // −90° about +X carries the model's +Z (up) to glTF's +Y.
  const std::string half = number(std::sqrt(0.5));
  nodes.insert(nodes.begin(), "{\"name\":" + quoted(root_name) + ",\"rotation\":[-" + half + ",0,0," + half +
                                  "],\"children\":[" + children + "]}");
  return "{\"asset\":{\"version\":\"2.0\",\"generator\":\"screwmesh\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
         "\"nodes\":" + Buffers::list(nodes) + ",\"meshes\":" + Buffers::list(meshes) +
         ",\"materials\":" + Buffers::list(materials) + "," + b.json_members() + "}";
}

void put_u32(std::string& out, std::uint32_t x) { out.append(reinterpret_cast<const char*>(&x), 4); }

}  // namespace

void write_glb(std::span<const core::Part> parts, const std::string& root_name, const std::filesystem::path& file,
               const std::filesystem::path& shown) {
  Buffers b;
  std::string json = gltf_json(parts, root_name, b);
  json.resize((json.size() + 3) & ~std::size_t(3), ' ');  // chunks are 4-byte aligned; JSON pads with spaces
  const std::string& bin = b.bin();
  const std::size_t total = 12 + 8 + json.size() + 8 + bin.size();
  if (total > 0xFFFFFFFFu) throw ExportError(shown.string() + ": too large for a glb (4 GiB)");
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
    throw ExportError(shown.string() + ": " + std::strerror(errno));
  if (std::fclose(out.release()) != 0) throw ExportError(shown.string() + ": " + std::strerror(errno));
}

}  // namespace screwmesh::export_
