#include "write_stl_ascii.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "screwmesh/core/error.h"
#include "stored_mesh.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

void put_float(std::string& out, float x) {
  char buffer[32];
  out += ' ';
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

std::string solid_name(const std::string& name) {
  std::string s = name.empty() ? "screwmesh" : name;
  for (char& c : s)
    if (std::isspace(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) < 0x20) c = '_';
  return s;
}

void put_facets(const StoredBatch& b, std::string& out) {
  for (std::size_t k = 0; k < b.size; ++k) {
    const double inv = 1.0 / std::sqrt(b.nx[k] * b.nx[k] + b.ny[k] * b.ny[k] + b.nz[k] * b.nz[k]);
    out += "  facet normal";
    put_float(out, float(b.nx[k] * inv));
    put_float(out, float(b.ny[k] * inv));
    put_float(out, float(b.nz[k] * inv));
    out += "\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      out += "      vertex";
      for (int i = 0; i < 3; ++i) put_float(out, (*b.corner[c][k])[i]);
      out += '\n';
    }
    out += "    endloop\n  endfacet\n";
  }
}

}  // namespace

std::size_t write_stl_ascii(std::span<const core::Part> parts, const std::filesystem::path& file,
                            const std::filesystem::path& shown) {
  std::unique_ptr<std::FILE, decltype(&std::fclose)> out(std::fopen(file.c_str(), "wb"), &std::fclose);
  if (!out) throw core::OutputError(shown.string() + ": " + std::strerror(errno));
  std::string text;
  const auto flush = [&] {
    if (std::fwrite(text.data(), 1, text.size(), out.get()) != text.size())
      throw core::OutputError(shown.string() + ": " + std::strerror(errno));
    text.clear();
  };
  std::size_t facets = 0;
  // One solid a part, named after it: readers that keep solids apart (assimp, PrusaSlicer) see the parts.
  for (const core::Part& part : parts) {
    const std::string solid = solid_name(part.name);
    text += "solid " + solid + "\n";
    const std::size_t before = facets;
    for_each_stored_batch(StoredMesh(part.mesh, part.name), [&](const StoredBatch& batch) {
      put_facets(batch, text);
      facets += batch.size;
      if (text.size() > (1u << 20)) flush();
    });
    if (facets == before) throw core::OutputError("part '" + part.name + "': no triangle to write");
    text += "endsolid " + solid + "\n";
  }
  flush();
  if (std::fclose(out.release()) != 0) throw core::OutputError(shown.string() + ": " + std::strerror(errno));
  return facets;
}

}  // namespace screwmesh::export_
