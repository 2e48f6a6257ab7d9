#pragma once
// Private to screwmesh_export: a glTF accessor's elements, checked against its bufferView and
// buffer before one byte of them is read.
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace screwmesh::export_ {

// A checked accessor: element i starts at data + i * stride and holds `components` values of
// componentType (5121 ubyte, 5123 ushort, 5125 uint, 5126 float).
struct GltfAccessor {
  const unsigned char* data = nullptr;
  std::uint64_t count = 0;
  std::uint64_t stride = 0;
  int component_type = 0;
  int components = 0;

  // Value k of element i as a double (little-endian, as glTF stores it).
  double value(std::uint64_t i, int k) const;
};

// The natural number at j (a JSON unsigned integer); InputError(where, what + ...) otherwise.
std::uint64_t gltf_natural(const nlohmann::json& j, const std::string& what, const std::string& where);

// accessors[index] of doc over bin (the BIN chunk, buffer 0), required to be of `type`
// ("SCALAR", "VEC3") and, when float_only, of float components (else of unsigned integers).
// Throws core::InputError(where, why) naming the accessor: a missing bufferView, a sparse
// accessor, a buffer other than the BIN chunk, ranges beyond the view or the buffer.
GltfAccessor gltf_accessor(const nlohmann::json& doc, std::string_view bin, std::uint64_t index,
                           const char* type, bool float_only, const std::string& where);

}  // namespace screwmesh::export_
