#pragma once
// A glTF binary read back by the tests themselves, independently of export's reader: its JSON,
// its BIN chunk, accessors as floats, and a node's own translation and rotation.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace screwmesh::test {

struct GlbFile {
  nlohmann::json doc;
  std::string bin;

  // Accessor a's elements as floats, row after row (count × components); fails the test on an
  // accessor that is not a float one.
  std::vector<float> floats(std::size_t a) const {
    const nlohmann::json& acc = doc["accessors"][a];
    EXPECT_EQ(acc["componentType"], 5126) << "accessor " << a;
    const nlohmann::json& view = doc["bufferViews"][acc["bufferView"].get<std::size_t>()];
    const std::string type = acc["type"];
    const std::size_t components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    const std::size_t n = acc["count"].get<std::size_t>() * components;
    const std::size_t at = view.value("byteOffset", std::size_t(0)) + acc.value("byteOffset", std::size_t(0));
    std::vector<float> out(n);
    EXPECT_LE(at + 4 * n, bin.size());
    if (at + 4 * n <= bin.size()) std::memcpy(out.data(), bin.data() + at, 4 * n);
    return out;
  }
  // Accessor a's unsigned integer elements (5121, 5123, 5125).
  std::vector<std::uint32_t> indices(std::size_t a) const {
    const nlohmann::json& acc = doc["accessors"][a];
    const nlohmann::json& view = doc["bufferViews"][acc["bufferView"].get<std::size_t>()];
    const int type = acc["componentType"];
    const std::size_t size = type == 5121 ? 1 : type == 5123 ? 2 : 4, n = acc["count"];
    const std::size_t at = view.value("byteOffset", std::size_t(0)) + acc.value("byteOffset", std::size_t(0));
    std::vector<std::uint32_t> out(n, 0);
    for (std::size_t i = 0; i < n && at + size * (i + 1) <= bin.size(); ++i)
      std::memcpy(&out[i], bin.data() + at + size * i, size);
    return out;
  }
  // The index of the node named `name`, or −1.
  int node(const std::string& name) const {
    for (std::size_t i = 0; i < doc["nodes"].size(); ++i)
      if (doc["nodes"][i].value("name", "") == name) return int(i);
    return -1;
  }
};

// Reads path as glb: header, JSON chunk, BIN chunk, each length checked (failing the test).
inline GlbFile read_glb_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  GlbFile g;
  std::uint32_t word[5] = {};
  if (bytes.size() < 20) {
    ADD_FAILURE() << path << ": too short for a glb";
    return g;
  }
  std::memcpy(word, bytes.data(), sizeof word);
  EXPECT_EQ(word[0], 0x46546C67u);  // "glTF"
  EXPECT_EQ(word[1], 2u);
  EXPECT_EQ(word[2], bytes.size());
  EXPECT_EQ(word[4], 0x4E4F534Au);  // "JSON"
  g.doc = nlohmann::json::parse(bytes.substr(20, word[3]));
  const std::size_t bin_at = 20 + word[3];
  std::uint32_t bin_header[2] = {};
  if (bin_at + 8 <= bytes.size()) std::memcpy(bin_header, bytes.data() + bin_at, 8);
  EXPECT_EQ(bin_header[1], 0x004E4942u);  // "BIN\0"
  EXPECT_EQ(bin_at + 8 + bin_header[0], bytes.size());
  g.bin = bytes.substr(std::min(bytes.size(), bin_at + 8), bin_header[0]);
  return g;
}

}  // namespace screwmesh::test
