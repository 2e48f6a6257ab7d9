#include "gltf_accessor.h"

#include <bit>
#include <cstring>

#include "screwmesh/core/error.h"

namespace screwmesh::export_ {
namespace {

static_assert(std::endian::native == std::endian::little, "glb is little-endian: add byte swapping");

int component_size(int type) { return type == 5121 ? 1 : type == 5123 ? 2 : 4; }

// The element `index` of the array doc[key], or InputError.
const nlohmann::json& element(const nlohmann::json& doc, const char* key, std::uint64_t index, const std::string& where) {
  const auto it = doc.find(key);
  if (it == doc.end() || !it->is_array() || index >= it->size() || !(*it)[index].is_object())
    throw core::InputError(where, std::string("glTF ") + key + "[" + std::to_string(index) + "] does not exist");
  return (*it)[index];
}

std::uint64_t natural_or(const nlohmann::json& j, const char* key, std::uint64_t fallback, const std::string& what,
                         const std::string& where) {
  const auto it = j.find(key);
  return it == j.end() ? fallback : gltf_natural(*it, what + " " + key, where);
}

}  // namespace

double GltfAccessor::value(std::uint64_t i, int k) const {
  const unsigned char* p = data + i * stride + std::uint64_t(k) * std::uint64_t(component_size(component_type));
  switch (component_type) {
    case 5121: return *p;
    case 5123: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case 5125: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    default: { float v; std::memcpy(&v, p, 4); return v; }
  }
}

std::uint64_t gltf_natural(const nlohmann::json& j, const std::string& what, const std::string& where) {
  if (!j.is_number_unsigned()) throw core::InputError(where, "glTF " + what + " is not a natural number");
  return j.get<std::uint64_t>();
}

GltfAccessor gltf_accessor(const nlohmann::json& doc, std::string_view bin, std::uint64_t index,
                           const char* type, bool float_only, const std::string& where) {
  const std::string name = "accessor " + std::to_string(index);
  const nlohmann::json& a = element(doc, "accessors", index, where);
  if (a.contains("sparse")) throw core::InputError(where, "glTF " + name + ": sparse accessors are not read");
  if (!a.contains("bufferView")) throw core::InputError(where, "glTF " + name + ": no bufferView");
  GltfAccessor out;
  out.component_type = int(natural_or(a, "componentType", 0, name, where));
  const bool ok_type = float_only ? out.component_type == 5126
                                  : out.component_type == 5121 || out.component_type == 5123 || out.component_type == 5125;
  if (!ok_type || a.value("type", "") != type)
    throw core::InputError(where, "glTF " + name + ": expected " + type + (float_only ? " of float" : " of unsigned integers"));
  out.components = std::string_view(type) == "VEC3" ? 3 : 1;
  out.count = natural_or(a, "count", 0, name, where);
  const std::uint64_t view_index = gltf_natural(a["bufferView"], name + " bufferView", where);
  const nlohmann::json& v = element(doc, "bufferViews", view_index, where);
  const std::string view_name = "bufferView " + std::to_string(view_index);
  const std::uint64_t buffer = natural_or(v, "buffer", ~std::uint64_t(0), view_name, where);
  const nlohmann::json& b = element(doc, "buffers", buffer, where);
  if (buffer != 0 || b.contains("uri")) throw core::InputError(where, "glTF " + view_name + ": only the glb's BIN chunk (buffer 0, no uri) is read");
  const std::uint64_t view_offset = natural_or(v, "byteOffset", 0, view_name, where);
  const std::uint64_t view_length = natural_or(v, "byteLength", 0, view_name, where);
  if (view_offset > bin.size() || view_length > bin.size() - view_offset)
    throw core::InputError(where, "glTF " + view_name + ": bytes " + std::to_string(view_offset) + " + " +
                                      std::to_string(view_length) + " beyond the BIN chunk (" + std::to_string(bin.size()) + ")");
  const std::uint64_t element_size = std::uint64_t(component_size(out.component_type) * out.components);
  out.stride = natural_or(v, "byteStride", element_size, view_name, where);
  if (out.stride < element_size) throw core::InputError(where, "glTF " + view_name + ": byteStride smaller than an element");
  const std::uint64_t offset = natural_or(a, "byteOffset", 0, name, where);
  if (out.count > 0 && (offset > view_length || element_size > view_length - offset ||
                        out.count - 1 > (view_length - offset - element_size) / out.stride))
    throw core::InputError(where, "glTF " + name + ": " + std::to_string(out.count) + " elements do not fit in " + view_name);
  out.data = reinterpret_cast<const unsigned char*>(bin.data()) + view_offset + offset;
  return out;
}

}  // namespace screwmesh::export_
