#pragma once
// Private to screwmesh_export: the header of a PLY file (format, elements, properties), read
// before any of its data is trusted.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace screwmesh::export_ {

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };
enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

// Bytes of one value of type t in a binary body.
std::size_t ply_type_size(PlyType t);

struct PlyProperty {
  static constexpr int kIndices = 10;
  std::string name;
  PlyType type = PlyType::f32;        // the value's (a list's items')
  bool is_list = false;
  PlyType count_type = PlyType::u8;   // a list's count, an integer type
  int role = -1;                      // 0..2 x, y, z; 3..5 red, green, blue; kIndices; -1 none
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  // The fewest bytes one record takes (binary: the fixed values and list counts; ascii: one
  // character per value).
  std::uint64_t min_record_bytes(PlyFormat f) const;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // the first byte after "end_header\n"
};

// The header at the start of bytes. Throws core::InputError(where, why) without the "ply" magic,
// with an unknown format, type or line, a property outside an element, a list counted by a
// non-integer type, or without end_header.
PlyHeader read_ply_header(std::string_view bytes, const std::string& where);

}  // namespace screwmesh::export_
