#include "ply_header.h"

#include <optional>

#include "read_text.h"
#include "screwmesh/core/error.h"

namespace screwmesh::export_ {
namespace {

std::optional<PlyType> parse_type(std::string_view w) {
  static constexpr std::pair<std::string_view, PlyType> kTypes[] = {
      {"char", PlyType::i8},    {"int8", PlyType::i8},     {"uchar", PlyType::u8},   {"uint8", PlyType::u8},
      {"short", PlyType::i16},  {"int16", PlyType::i16},   {"ushort", PlyType::u16}, {"uint16", PlyType::u16},
      {"int", PlyType::i32},    {"int32", PlyType::i32},   {"uint", PlyType::u32},   {"uint32", PlyType::u32},
      {"float", PlyType::f32},  {"float32", PlyType::f32}, {"double", PlyType::f64}, {"float64", PlyType::f64}};
  for (const auto& [name, t] : kTypes)
    if (w == name) return t;
  return std::nullopt;
}

int role_of(std::string_view element, std::string_view name, bool is_list) {
  if (element == "vertex" && !is_list) {
    static constexpr std::string_view kRoles[] = {"x", "y", "z", "red", "green", "blue"};
    for (int i = 0; i < 6; ++i)
      if (name == kRoles[i]) return i;
    if (name == "r" || name == "diffuse_red") return 3;
    if (name == "g" || name == "diffuse_green") return 4;
    if (name == "b" || name == "diffuse_blue") return 5;
  }
  if (element == "face" && is_list && (name == "vertex_indices" || name == "vertex_index")) return PlyProperty::kIndices;
  return -1;
}

PlyType type_or_throw(std::string_view w, std::size_t line, const std::string& where) {
  const auto t = parse_type(w);
  if (!t) throw core::InputError(where, "PLY header line " + std::to_string(line) + ": unknown type '" + std::string(w.substr(0, 40)) + "'");
  return *t;
}

PlyProperty parse_property(std::string_view line, std::string_view element, std::size_t n, const std::string& where) {
  std::size_t at = 0;
  next_word(line, at);  // "property"
  PlyProperty p;
  std::string_view w = next_word(line, at);
  if (w == "list") {
    p.is_list = true;
    p.count_type = type_or_throw(next_word(line, at), n, where);
    if (p.count_type == PlyType::f32 || p.count_type == PlyType::f64)
      throw core::InputError(where, "PLY header line " + std::to_string(n) + ": a list counted by a float type");
    w = next_word(line, at);
  }
  p.type = type_or_throw(w, n, where);
  p.name = std::string(next_word(line, at));
  if (p.name.empty()) throw core::InputError(where, "PLY header line " + std::to_string(n) + ": a property without a name");
  p.role = role_of(element, p.name, p.is_list);
  return p;
}

PlyFormat parse_format(std::string_view line, std::size_t n, const std::string& where) {
  std::size_t at = 0;
  next_word(line, at);
  const std::string_view f = next_word(line, at);
  if (f == "ascii") return PlyFormat::ascii;
  if (f == "binary_little_endian") return PlyFormat::binary_little_endian;
  if (f == "binary_big_endian") return PlyFormat::binary_big_endian;
  throw core::InputError(where, "PLY header line " + std::to_string(n) + ": unknown format '" + std::string(f.substr(0, 40)) + "'");
}

}  // namespace

std::size_t ply_type_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    case PlyType::f64: return 8;
  }
  return 1;
}

std::uint64_t PlyElement::min_record_bytes(PlyFormat f) const {
  std::uint64_t n = 0;
  for (const PlyProperty& p : properties) n += f == PlyFormat::ascii ? 1 : ply_type_size(p.is_list ? p.count_type : p.type);
  return n;
}

PlyHeader read_ply_header(std::string_view bytes, const std::string& where) {
  if (!bytes.starts_with("ply\n") && !bytes.starts_with("ply\r\n")) throw core::InputError(where, "not a PLY file: no 'ply' line first");
  PlyHeader h;
  std::size_t at = 0;
  next_line(bytes, at);
  bool has_format = false;
  for (std::size_t n = 2; at < bytes.size(); ++n) {
    const std::string_view line = next_line(bytes, at);
    std::size_t w = 0;
    const std::string_view keyword = next_word(line, w);
    if (keyword == "end_header") {
      if (!has_format) throw core::InputError(where, "PLY header without a format line");
      h.body_offset = at;
      return h;
    }
    if (keyword == "format") h.format = parse_format(line, n, where), has_format = true;
    else if (keyword == "element") {
      PlyElement e;
      e.name = std::string(next_word(line, w));
      const auto count = parse_integer(next_word(line, w));
      if (e.name.empty() || !count || *count < 0)
        throw core::InputError(where, "PLY header line " + std::to_string(n) + ": an element needs a name and a count >= 0");
      e.count = std::uint64_t(*count);
      h.elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (h.elements.empty()) throw core::InputError(where, "PLY header line " + std::to_string(n) + ": a property before any element");
      h.elements.back().properties.push_back(parse_property(line, h.elements.back().name, n, where));
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty())
      throw core::InputError(where, "PLY header line " + std::to_string(n) + ": unknown keyword '" + std::string(keyword.substr(0, 40)) + "'");
  }
  throw core::InputError(where, "PLY header without end_header");
}

}  // namespace screwmesh::export_
