#include "read_stl.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "read_text.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

static_assert(std::endian::native == std::endian::little, "binary STL is little-endian: add byte swapping");

float float_at(std::string_view bytes, std::size_t at) {
  float f;
  std::memcpy(&f, bytes.data() + at, 4);
  return f;
}

core::TriangleMesh read_binary(std::string_view bytes, const std::string& where, const ReadLimits& limits) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  check_fits(count, 50, bytes.size() - 84, "binary STL facets", where);
  check_budget(0, count, limits.triangles, "triangles", where);
  check_budget(0, std::uint64_t(count) * 3, limits.vertices, "vertices", where);
  core::TriangleMesh mesh;
  mesh.vertices.reserve(std::size_t(count) * 3);
  mesh.triangles.reserve(count);
  for (std::uint32_t f = 0; f < count; ++f) {
    const std::size_t at = 84 + 50 * std::size_t(f) + 12;  // after the facet normal
    for (int k = 0; k < 3; ++k) {
      const float x = float_at(bytes, at + 12 * k), y = float_at(bytes, at + 12 * k + 4), z = float_at(bytes, at + 12 * k + 8);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw core::InputError(where, "facet " + std::to_string(f) + ": a coordinate is not finite");
      mesh.vertices.emplace_back(x, y, z);
    }
    const auto v = std::uint32_t(3 * f);
    mesh.triangles.push_back({v, v + 1, v + 2});
  }
  return mesh;
}

// Expects the next word to be `keyword`.
void expect(std::string_view text, std::size_t& at, std::string_view keyword, std::size_t facet,
            const std::string& where) {
  const std::string_view word = next_word(text, at);
  if (word != keyword)
    throw core::InputError(where, "ASCII STL facet " + std::to_string(facet) + ": expected '" + std::string(keyword) +
                                      "', found '" + std::string(word.substr(0, 40)) + "'");
}

core::TriangleMesh read_ascii(std::string_view text, const std::string& where, const ReadLimits& limits) {
  core::TriangleMesh mesh;
  std::size_t at = 0;
  next_word(text, at);   // "solid"
  next_line(text, at);   // its name
  for (std::string_view word = next_word(text, at); !word.empty(); word = next_word(text, at)) {
    if (word == "endsolid") {  // several solids in one file: all of them, in one part
      next_line(text, at);
      continue;
    }
    if (word == "solid") {
      next_line(text, at);
      continue;
    }
    const std::size_t f = mesh.triangles.size();
    if (word != "facet") throw core::InputError(where, "ASCII STL facet " + std::to_string(f) + ": expected 'facet'");
    // "normal nx ny nz": ignored, the normal is the corners'.
    if (std::size_t after = at; next_word(text, after) == "normal") {
      at = after;
      for (int k = 0; k < 3; ++k) next_word(text, at);
    }
    expect(text, at, "outer", f, where);
    expect(text, at, "loop", f, where);
    check_budget(mesh.triangles.size(), 1, limits.triangles, "triangles", where);
    check_budget(mesh.vertices.size(), 3, limits.vertices, "vertices", where);
    for (int k = 0; k < 3; ++k) {
      expect(text, at, "vertex", f, where);
      double c[3];
      for (double& x : c) {
        const auto v = parse_float_number(next_word(text, at));
        if (!v) throw core::InputError(where, "ASCII STL facet " + std::to_string(f) + ": a coordinate is not a finite number");
        x = *v;
      }
      mesh.vertices.emplace_back(c[0], c[1], c[2]);
    }
    expect(text, at, "endloop", f, where);
    expect(text, at, "endfacet", f, where);
    const auto v = std::uint32_t(3 * f);
    mesh.triangles.push_back({v, v + 1, v + 2});
  }
  return mesh;
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t at = 0;
  return next_word(bytes.substr(0, 512), at) == "solid";
}

}  // namespace

std::vector<core::Part> read_stl(std::string_view bytes, const std::string& where, const ReadLimits& limits) {
  core::Part part;
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    // A binary header may start with "solid" too (some exporters write it): the size decides.
    if (bytes.size() - 84 == 50 * std::uint64_t(count) || !starts_with_solid(bytes)) {
      part.mesh = read_binary(bytes, where, limits);
      return {std::move(part)};
    }
  }
  if (!starts_with_solid(bytes))
    throw core::InputError(where, "not an STL file: " + std::to_string(bytes.size()) +
                                      " bytes, shorter than a binary header (84) and not starting with 'solid'");
  part.mesh = read_ascii(bytes, where, limits);
  return {std::move(part)};
}

}  // namespace screwmesh::export_
