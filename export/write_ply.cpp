#include "write_ply.h"

#include <array>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "colour_channel.h"
#include "float_precision.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

static_assert(std::endian::native == std::endian::little, "the PLY written is little-endian: add byte swapping");

template <class T>
void put(std::string& out, T x) {
  out.append(reinterpret_cast<const char*>(&x), sizeof x);
}

std::string header(std::size_t vertices, std::size_t faces) {
  return "ply\nformat binary_little_endian 1.0\ncomment millimetres, written by screwmesh\n"
         "element vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n"
         "element face " + std::to_string(faces) + "\nproperty list uchar uint vertex_indices\nend_header\n";
}

}  // namespace

void write_ply(std::span<const core::Part> parts, const std::filesystem::path& file, const std::filesystem::path& shown) {
  std::size_t nv = 0, nt = 0;
  for (const core::Part& p : parts) nv += p.mesh.vertices.size(), nt += p.mesh.triangles.size();
  if (nv > 0xFFFFFFFFu) throw core::OutputError(shown.string() + ": too many vertices for 32-bit indices");
  std::string bytes = header(nv, nt);
  bytes.reserve(bytes.size() + 15 * nv + 13 * nt);
  for (const core::Part& p : parts) {
    const std::array<std::uint8_t, 3> rgb = colour_channels(p.color);
    for (const geom::Vec3& v : p.mesh.vertices) {
      for (int k = 0; k < 3; ++k) put(bytes, stored_float(v[k]));
      for (std::uint8_t c : rgb) put(bytes, c);
    }
  }
  std::uint32_t base = 0;
  for (const core::Part& p : parts) {
    for (const auto& t : p.mesh.triangles) {
      put(bytes, std::uint8_t(3));
      for (std::uint32_t i : t) put(bytes, base + i);
    }
    base += std::uint32_t(p.mesh.vertices.size());
  }
  std::unique_ptr<std::FILE, decltype(&std::fclose)> out(std::fopen(file.c_str(), "wb"), &std::fclose);
  if (!out || std::fwrite(bytes.data(), 1, bytes.size(), out.get()) != bytes.size())
    throw core::OutputError(shown.string() + ": " + std::strerror(errno));
  if (std::fclose(out.release()) != 0) throw core::OutputError(shown.string() + ": " + std::strerror(errno));
}

}  // namespace screwmesh::export_
