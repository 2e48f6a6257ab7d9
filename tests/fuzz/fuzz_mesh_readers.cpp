// libFuzzer target for every mesh reader behind `screwmesh check` (read_mesh_bytes): the first
// byte picks the format ('S' STL, 'P' PLY, 'O' OBJ, 'G' glb, 'M' 3MF; any other byte by its value
// modulo 5), the rest is the file's bytes. For OBJ, bytes after the first NUL are the .mtl its
// mtllib line names. Every input must either give parts or throw InputError (exit 2); any other
// exception, a crash, a hang, a sanitizer report or memory past -rss_limit_mb is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "read_mesh_bytes.h"

namespace {

constexpr const char* kExtensions[] = {".stl", ".ply", ".obj", ".glb", ".3mf"};

const char* extension_for(std::uint8_t selector) {
  switch (selector) {
    case 'S': return ".stl";
    case 'P': return ".ply";
    case 'O': return ".obj";
    case 'G': return ".glb";
    case 'M': return ".3mf";
    default: return kExtensions[selector % 5];
  }
}

// Smaller than the documented limits, so that a run stays within libFuzzer's memory limit and
// the limits themselves are reached by small inputs.
screwmesh::export_::ReadLimits fuzz_limits() {
  screwmesh::export_::ReadLimits l;
  l.file_bytes = 1 << 20;
  l.inflated_bytes = 8 << 20;
  l.triangles = 1 << 18;
  l.vertices = 1 << 18;
  return l;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view ext = extension_for(data[0]);
  std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::string_view mtl;
  if (ext == ".obj") {
    if (const auto nul = bytes.find('\0'); nul != std::string_view::npos) mtl = bytes.substr(nul + 1), bytes = bytes.substr(0, nul);
  }
  const screwmesh::export_::ReadBeside beside = [&](const std::string&) -> std::optional<std::string> {
    if (mtl.empty()) return std::nullopt;
    return std::string(mtl);
  };
  try {
    (void)screwmesh::export_::read_mesh_bytes(bytes, ext, "fuzz", "<fuzz>", fuzz_limits(), beside);
  } catch (const screwmesh::core::InputError&) {
  }
  return 0;
}
