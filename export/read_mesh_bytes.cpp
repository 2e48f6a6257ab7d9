#include "read_mesh_bytes.h"

#include "read_3mf.h"
#include "read_glb.h"
#include "read_ply.h"
#include "read_stl.h"
#include "weld_vertices.h"
#include "screwmesh/core/part.h"

#include <limits>

namespace screwmesh::export_ {
namespace {

// Transforms (glb nodes, 3MF items) may carry a float file's coordinates out of what any mesh
// file holds; the checks downstream need finite, float-sized numbers.
void check_coordinates(const core::Part& p, const std::string& where) {
  constexpr double kMax = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < p.mesh.vertices.size(); ++i)
    if (!(p.mesh.vertices[i].cwiseAbs().maxCoeff() <= kMax))
      throw core::InputError(where, "part '" + p.name + "' vertex " + std::to_string(i) +
                                        ": a coordinate is not finite or beyond float range");
}

}  // namespace

std::vector<core::Part> read_mesh_bytes(std::string_view bytes, std::string_view extension, const std::string& stem,
                                        const std::string& where, const ReadLimits& limits, const ReadBeside& beside) {
  std::vector<core::Part> parts;
  if (extension == ".stl") parts = read_stl(bytes, where, limits);
  else if (extension == ".ply") parts = read_ply(bytes, where, limits);
  else if (extension == ".obj") parts = read_obj(bytes, where, limits, beside);
  else if (extension == ".glb") parts = read_glb(bytes, where, limits);
  else if (extension == ".3mf") parts = read_3mf(bytes, where, limits);
  else
    throw core::InputError(where, "unknown mesh file extension '" + std::string(extension) + "' (read: " +
                                      std::string(kReadableExtensions) + ")");
  std::vector<core::Part> out;
  for (core::Part& p : parts) {
    if (p.mesh.empty()) continue;
    if (p.name.empty()) p.name = stem;
    check_coordinates(p, where);
    p.mesh = weld_vertices(p.mesh);
    out.push_back(std::move(p));
  }
  if (out.empty()) throw core::InputError(where, "the file holds no triangle");
  return out;
}

}  // namespace screwmesh::export_
