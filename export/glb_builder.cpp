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
#include "screwmesh/export/export_error.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {

static_assert(std::endian::native == std::endian::little, "glb is little-endian: add byte swapping");

std::string glb_number(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

std::string glb_quoted(const std::string& s) {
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

std::string glb_numbers(const float* values, std::size_t n) {
  std::string out = "[";
  for (std::size_t k = 0; k < n; ++k) {
    if (k) out += ',';
    out += glb_number(values[k]);
  }
  return out + "]";
}

int GlbBuffers::view(const void* data, std::size_t size, int target) {
  const std::size_t offset = bin_.size();
  bin_.append(static_cast<const char*>(data), size);
  bin_.resize((bin_.size() + 3) & ~std::size_t(3), '\0');
  std::string v = "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" + std::to_string(size);
  if (target) v += ",\"target\":" + std::to_string(target);
  views_.push_back(v + "}");
  return int(views_.size()) - 1;
}

int GlbBuffers::accessor(int view, int component, std::size_t count, const char* type, const std::string& extra) {
  accessors_.push_back("{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" + std::to_string(component) +
                       ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + extra + "}");
  return int(accessors_.size()) - 1;
}

std::string GlbBuffers::json_members() const {
  return "\"buffers\":[{\"byteLength\":" + std::to_string(bin_.size()) + "}],\"bufferViews\":" + list(views_) +
         ",\"accessors\":" + list(accessors_);
}

std::string GlbBuffers::list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += ',';
    out += items[i];
  }
  return out + "]";
}

// No NORMAL: glTF readers then compute flat normals (glTF 2.0, "Meshes": "client implementations
// MUST calculate flat normals"), the facets' own; a NORMAL attribute would need a vertex split at
// every crease, which opens the solid as readers see it (Blender: one piece per smooth patch).
std::string glb_primitive(const core::TriangleMesh& mesh, int material, GlbBuffers& b) {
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
                                  ",\"min\":" + glb_numbers(lo.data(), 3) + ",\"max\":" + glb_numbers(hi.data(), 3));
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
  return "{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"indices\":" + std::to_string(indices) +
         ",\"material\":" + std::to_string(material) + ",\"mode\":4}";
}

std::string glb_material(const core::Part& part) {
  return "{\"name\":" + glb_quoted(part.name) + ",\"pbrMetallicRoughness\":{\"baseColorFactor\":[" +
         glb_number(part.color.x()) + "," + glb_number(part.color.y()) + "," + glb_number(part.color.z()) +
         ",1],\"metallicFactor\":0,\"roughnessFactor\":0.5}}";
}

namespace {
void put_u32(std::string& out, std::uint32_t x) { out.append(reinterpret_cast<const char*>(&x), 4); }
}  // namespace

void write_glb_container(std::string json, const std::string& bin, const std::filesystem::path& file,
                         const std::filesystem::path& shown) {
  json.resize((json.size() + 3) & ~std::size_t(3), ' ');  // chunks are 4-byte aligned; JSON pads with spaces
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
