#include "screwmesh/export/mesh_format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace screwmesh::export_ {
namespace {

constexpr std::array kFormats = {MeshFormat::stl_binary, MeshFormat::stl_ascii, MeshFormat::obj,
                                 MeshFormat::ply, MeshFormat::glb, MeshFormat::threemf};
constexpr std::array kSpecFormats = {MeshFormat::stl_binary, MeshFormat::stl_ascii, MeshFormat::obj, MeshFormat::ply,
                                     MeshFormat::glb,        MeshFormat::threemf,   MeshFormat::step};

std::string lower(std::string s) {
  std::ranges::transform(s, s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

std::span<const MeshFormat> all_formats() { return kFormats; }

std::span<const MeshFormat> spec_formats() { return kSpecFormats; }

std::string_view format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::stl_binary: return "stl";
    case MeshFormat::stl_ascii: return "stl-ascii";
    case MeshFormat::obj: return "obj";
    case MeshFormat::ply: return "ply";
    case MeshFormat::glb: return "glb";
    case MeshFormat::threemf: return "3mf";
    case MeshFormat::step: return "step";
  }
  return "?";
}

std::optional<MeshFormat> parse_format(std::string_view name) {
  for (MeshFormat f : kSpecFormats)
    if (format_name(f) == name) return f;
  return std::nullopt;
}

std::string_view extension(MeshFormat f) {
  switch (f) {
    case MeshFormat::stl_binary:
    case MeshFormat::stl_ascii: return ".stl";
    case MeshFormat::obj: return ".obj";
    case MeshFormat::ply: return ".ply";
    case MeshFormat::glb: return ".glb";
    case MeshFormat::threemf: return ".3mf";
    case MeshFormat::step: return ".step";
  }
  return "";
}

bool keeps_parts(MeshFormat f) {
  return f == MeshFormat::obj || f == MeshFormat::glb || f == MeshFormat::threemf || f == MeshFormat::step;
}

double file_units_per_millimetre(MeshFormat f) { return f == MeshFormat::glb ? 1e-3 : 1.0; }

double file_units_per_millimetre(const std::filesystem::path& path) {
  const std::string ext = lower(path.extension().string());
  return ext == ".glb" || ext == ".gltf" ? 1e-3 : 1.0;
}

}  // namespace screwmesh::export_
