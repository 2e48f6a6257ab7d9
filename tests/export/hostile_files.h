#pragma once
// The bytes of small mesh files, well formed or lying, built in the test (test_hostile_files.cpp).
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <zip.h>

namespace screwmesh::test {

inline std::string le32(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }
inline std::string f32(float v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

// A binary STL whose header declares `declared` facets and holds `facets` (9 coordinates each).
inline std::string binary_stl(std::uint32_t declared, const std::vector<std::array<float, 9>>& facets) {
  std::string s(80, ' ');
  s += le32(declared);
  for (const auto& f : facets) {
    s += std::string(12, '\0');
    for (float c : f) s += f32(c);
    s += std::string(2, '\0');
  }
  return s;
}

inline const std::vector<std::array<float, 9>> kTetraFacets = {
    {0, 0, 0, 0, 1, 0, 1, 0, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1}, {0, 0, 0, 0, 0, 1, 0, 1, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}};

// "ply", the format line, the rest of the header and end_header, then body.
inline std::string ply(const std::string& format, const std::string& header, const std::string& body) {
  return "ply\nformat " + format + " 1.0\n" + header + "end_header\n" + body;
}

inline const std::string kTriangleHeader =
    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
    "property list uchar int vertex_indices\n";

// A glb of JSON j and BIN chunk bin; json_length and total_length replace the true ones when set.
inline std::string glb(const nlohmann::json& j, std::string bin, std::int64_t json_length = -1,
                       std::int64_t total_length = -1, std::int64_t bin_length = -1) {
  std::string js = j.dump();
  js.resize((js.size() + 3) & ~std::size_t(3), ' ');
  bin.resize((bin.size() + 3) & ~std::size_t(3), '\0');
  const std::size_t total = 12 + 8 + js.size() + (bin.empty() ? 0 : 8 + bin.size());
  std::string s = le32(0x46546C67u) + le32(2) + le32(std::uint32_t(total_length >= 0 ? total_length : std::int64_t(total)));
  s += le32(std::uint32_t(json_length >= 0 ? json_length : std::int64_t(js.size()))) + le32(0x4E4F534Au) + js;
  if (!bin.empty()) s += le32(std::uint32_t(bin_length >= 0 ? bin_length : std::int64_t(bin.size()))) + le32(0x004E4942u) + bin;
  return s;
}

// The JSON of a one-triangle glb (3 float positions, 3 ushort indices in a 48-byte BIN chunk).
inline nlohmann::json triangle_gltf() {
  return nlohmann::json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
    "nodes":[{"name":"tri","mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
    "buffers":[{"byteLength":44}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                 {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
}

inline std::string triangle_bin(std::uint16_t last_index = 2) {
  std::string b;
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b += f32(c);
  for (std::uint16_t i : {std::uint16_t(0), std::uint16_t(1), last_index}) b += std::string(reinterpret_cast<const char*>(&i), 2);
  return b + std::string(2, '\0');
}

// A 3MF model part: `resources` and `build` inside <model unit="millimeter">.
inline std::string model_xml(const std::string& resources, const std::string& build) {
  return R"(<?xml version="1.0" encoding="UTF-8"?><model unit="millimeter" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources>)" +
         resources + "</resources><build>" + build + "</build></model>";
}

inline const std::string kTriangleObject =
    R"(<object id="1" name="tri" type="model"><mesh><vertices><vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/>)"
    R"(<vertex x="0" y="1" z="0"/></vertices><triangles><triangle v1="0" v2="1" v3="2"/></triangles></mesh></object>)";

// The bytes of a zip at path holding each (name, text) entry, deflated (level 1 for speed).
inline std::string zip_bytes(const std::filesystem::path& path, const std::vector<std::pair<std::string, std::string>>& entries) {
  int code = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  for (const auto& [name, text] : entries) {
    zip_source_t* s = zip_source_buffer(z, text.data(), text.size(), 0);
    const zip_int64_t i = zip_file_add(z, name.c_str(), s, ZIP_FL_OVERWRITE);
    zip_set_file_compression(z, zip_uint64_t(i), ZIP_CM_DEFLATE, 1);
  }
  zip_close(z);
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace screwmesh::test
