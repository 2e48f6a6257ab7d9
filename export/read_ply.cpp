#include "read_ply.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "ply_header.h"
#include "read_text.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

// The values of the body, one at a time, in the file's encoding; InputError when they run out.
class PlyValues {
 public:
  PlyValues(std::string_view body, PlyFormat format, const std::string& where)
      : body_(body), format_(format), where_(where) {}

  double next(PlyType t, std::string_view element, std::uint64_t record) {
    if (format_ == PlyFormat::ascii) {
      const std::string_view word = next_word(body_, at_);
      const auto v = t == PlyType::f32 || t == PlyType::f64 ? parse_float_number(word) : as_double(parse_integer(word));
      if (!v) fail(element, record, word.empty() ? "the data ends early" : std::string("'").append(word.substr(0, 40)).append("' is not a number"));
      return *v;
    }
    const std::size_t n = ply_type_size(t);
    if (body_.size() - at_ < n) fail(element, record, "the data ends early");
    unsigned char b[8];
    std::memcpy(b, body_.data() + at_, n);
    at_ += n;
    if ((format_ == PlyFormat::binary_big_endian) == (std::endian::native == std::endian::little))
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    return decode(t, b);
  }

  std::uint64_t left() const { return body_.size() - at_; }

 private:
  static std::optional<double> as_double(std::optional<std::int64_t> i) {
    return i ? std::optional<double>(double(*i)) : std::nullopt;
  }
  static double decode(PlyType t, const unsigned char* b) {
    switch (t) {
      case PlyType::i8: return double(std::int8_t(b[0]));
      case PlyType::u8: return double(b[0]);
      case PlyType::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::f32: { float v; std::memcpy(&v, b, 4); return v; }
      case PlyType::f64: { double v; std::memcpy(&v, b, 8); return double(float(v)); }
    }
    return 0;
  }
  [[noreturn]] void fail(std::string_view element, std::uint64_t record, const std::string& why) const {
    throw core::InputError(where_, std::string("PLY ").append(element) + " " + std::to_string(record) + ": " + why);
  }
  std::string_view body_;
  PlyFormat format_;
  const std::string& where_;
  std::size_t at_ = 0;
};

struct Reading {
  core::TriangleMesh mesh;
  geom::Vec3 colour_sum = geom::Vec3::Zero();
  std::uint64_t coloured = 0;
  std::uint64_t vertex_count = 0;  // as the header declares it: indices are checked against it
};

void read_vertex(const PlyElement& e, std::uint64_t record, PlyValues& values, Reading& r, const std::string& where) {
  double xyz[3] = {0, 0, 0}, rgb[3] = {0, 0, 0};
  bool has_rgb = false;
  for (const PlyProperty& p : e.properties) {
    if (p.is_list) {  // a list in the vertex element: its values are skipped
      const double n = values.next(p.count_type, e.name, record);
      for (double i = 0; i < n; ++i) values.next(p.type, e.name, record);
      continue;
    }
    const double v = values.next(p.type, e.name, record);
    if (p.role >= 0 && p.role < 3) xyz[p.role] = v;
    if (p.role >= 3) {
      rgb[p.role - 3] = p.type == PlyType::f32 || p.type == PlyType::f64 ? v : v / 255.0;
      has_rgb = true;
    }
  }
  if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
    throw core::InputError(where, "PLY vertex " + std::to_string(record) + ": a coordinate is not finite");
  r.mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
  if (has_rgb) r.colour_sum += geom::Vec3(rgb[0], rgb[1], rgb[2]), ++r.coloured;
}

// A value as the file wrote it: an integer without decimals, anything else as %g.
std::string shown(double v) {
  if (std::floor(v) == v && std::abs(v) < 9e15) return std::to_string(std::int64_t(v));
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::uint32_t checked_index(double v, std::uint64_t face, const Reading& r, const std::string& where) {
  // Compared as doubles first: casting a value beyond the integers' range is undefined.
  if (!(v >= 0 && v < double(r.vertex_count) && std::floor(v) == v))
    throw core::InputError(where, "face " + std::to_string(face) + ": vertex index " + shown(v) + " out of range [0, " +
                                      std::to_string(r.vertex_count) + ")");
  return std::uint32_t(v);
}

void read_face(const PlyElement& e, std::uint64_t record, PlyValues& values, Reading& r, const ReadLimits& limits,
               const std::string& where) {
  for (const PlyProperty& p : e.properties) {
    if (!p.is_list) {
      values.next(p.type, e.name, record);
      continue;
    }
    const double n = values.next(p.count_type, e.name, record);
    if (!(n >= 0 && n <= double(values.left())))  // every index takes a byte (ascii: a digit) at least
      throw core::InputError(where, "face " + std::to_string(record) + ": list of " + shown(n) +
                                        " indices longer than the data left");
    const auto count = std::uint64_t(n);
    const bool indices = p.role == PlyProperty::kIndices;
    if (indices && count >= 3) check_budget(r.mesh.triangles.size(), count - 2, limits.triangles, "triangles", where);
    std::uint32_t first = 0, previous = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
      const double v = values.next(p.type, e.name, record);
      if (!indices) continue;
      const std::uint32_t index = checked_index(v, record, r, where);
      if (i == 0) first = index;
      if (i >= 2) r.mesh.triangles.push_back({first, previous, index});  // a fan
      previous = index;
    }
  }
}

void require_xyz(const PlyElement& e, const std::string& where) {
  bool has[3] = {false, false, false};
  for (const PlyProperty& p : e.properties)
    if (p.role >= 0 && p.role < 3) has[p.role] = true;
  if (!has[0] || !has[1] || !has[2]) throw core::InputError(where, "PLY vertex element without x, y and z");
}

}  // namespace

std::vector<core::Part> read_ply(std::string_view bytes, const std::string& where, const ReadLimits& limits) {
  const PlyHeader header = read_ply_header(bytes, where);
  PlyValues values(bytes.substr(header.body_offset), header.format, where);
  Reading r;
  for (const PlyElement& e : header.elements)
    if (e.name == "vertex") r.vertex_count += e.count;
  check_budget(0, r.vertex_count, limits.vertices, "vertices", where);
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex" && e.count > 0) require_xyz(e, where);
    if (e.properties.empty()) continue;  // records of no bytes: nothing to read
    // Every record takes at least min_record_bytes (ascii: a character per value): a count the
    // data cannot hold is refused before anything is reserved.
    check_fits(e.count, e.min_record_bytes(header.format), values.left() + 1, "PLY element '" + e.name + "'", where);
    if (e.name == "vertex") r.mesh.vertices.reserve(r.mesh.vertices.size() + e.count);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      if (e.name == "vertex") read_vertex(e, i, values, r, where);
      else if (e.name == "face") read_face(e, i, values, r, limits, where);
      else
        for (const PlyProperty& p : e.properties) {
          const double n = p.is_list ? values.next(p.count_type, e.name, i) : 1;
          if (!(n >= 0 && n <= double(values.left()))) throw core::InputError(where, "PLY " + e.name + ": list longer than the data left");
          for (double k = 0; k < n; ++k) values.next(p.type, e.name, i);
        }
    }
  }
  core::Part part;
  part.mesh = std::move(r.mesh);
  if (r.coloured > 0) part.color = r.colour_sum / double(r.coloured);
  return {std::move(part)};
}

}  // namespace screwmesh::export_
