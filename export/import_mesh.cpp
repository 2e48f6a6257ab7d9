#include "screwmesh/export/import_mesh.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

#include "read_mesh_bytes.h"
#include "screwmesh/core/error.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::ranges::transform(ext, ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// The bytes of a regular file of at most max_bytes; nullopt when it is missing or not regular.
// Throws core::InputError(path, why) when it is larger or cannot be read.
std::optional<std::string> file_bytes(const std::filesystem::path& path, std::uint64_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw core::InputError(path.string(), "cannot read: " + ec.message());
  if (size > max_bytes)
    throw core::InputError(path.string(), std::to_string(size) + " bytes, over the reading limit of " + std::to_string(max_bytes));
  std::ifstream in(path, std::ios::binary);
  std::string bytes(std::size_t(size), '\0');
  if (!in.read(bytes.data(), std::streamsize(size)) || in.gcount() != std::streamsize(size))
    throw core::InputError(path.string(), "cannot read the file (it changed while read, or an I/O error)");
  return bytes;
}

}  // namespace

std::vector<core::Part> import_parts(const std::filesystem::path& path) {
  const std::string where = path.string();
  const ReadLimits limits;
  const auto bytes = file_bytes(path, limits.file_bytes);
  if (!bytes) throw core::InputError(where, "no such file");
  const ReadBeside beside = [&](const std::string& name) -> std::optional<std::string> {
    try {
      return file_bytes(path.parent_path() / name, limits.file_bytes);
    } catch (const core::InputError&) {
      return std::nullopt;  // an unreadable .mtl leaves the parts grey, as a missing one does
    }
  };
  return read_mesh_bytes(*bytes, lower_extension(path), path.stem().string(), where, limits, beside);
}

namespace {

// What the first bytes say the format is: glb and 3MF (a zip) by their magic, PLY by its
// first line, binary STL by its size (84 + 50 per triangle), ASCII STL by "solid", OBJ by its
// vertex lines; "" when none fits.
std::string sniffed_extension(std::string_view b) {
  if (b.starts_with("glTF")) return ".glb";
  if (b.starts_with("PK\x03\x04")) return ".3mf";
  if (b.starts_with("ply\n") || b.starts_with("ply\r\n")) return ".ply";
  if (b.size() >= 84) {
    std::uint32_t n = 0;
    for (int k = 3; k >= 0; --k) n = (n << 8) | std::uint8_t(b[80 + std::size_t(k)]);
    if (84 + 50 * std::uint64_t(n) == b.size()) return ".stl";
  }
  if (b.starts_with("solid")) return ".stl";
  if (b.starts_with("v ") || b.find("\nv ") != std::string_view::npos) return ".obj";
  return "";
}

// All parts in one mesh, each part's vertices kept apart.
core::TriangleMesh merged(const std::vector<core::Part>& parts) {
  core::TriangleMesh all;
  for (const core::Part& part : parts) {
    const auto base = std::uint32_t(all.vertices.size());
    all.vertices.insert(all.vertices.end(), part.mesh.vertices.begin(), part.mesh.vertices.end());
    for (const auto& t : part.mesh.triangles) all.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
  return all;
}

}  // namespace

core::TriangleMesh import_mesh_bytes(std::string_view bytes, const std::string& where) {
  const ReadLimits limits;
  check_budget(0, bytes.size(), limits.file_bytes, "bytes", where);
  const std::string extension = sniffed_extension(bytes);
  if (extension.empty())
    throw core::InputError(where, "not a mesh file screwmesh reads (binary or ASCII STL, PLY, OBJ, glb, 3MF)");
  const ReadBeside nothing_beside = [](const std::string&) -> std::optional<std::string> { return std::nullopt; };
  return merged(read_mesh_bytes(bytes, extension, "stdin", where, limits, nothing_beside));
}

core::TriangleMesh import_mesh(const std::filesystem::path& path) {
  return merged(import_parts(path));
}

}  // namespace screwmesh::export_
