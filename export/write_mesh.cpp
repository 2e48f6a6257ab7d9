#include "screwmesh/export/write_mesh.h"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include "assimp_scene.h"
#include "screwmesh/core/error.h"
#include "screwmesh/export/remove_degenerate_triangles.h"
#include "root_name.h"
#include "staging_io_system.h"
#include "write_3mf.h"
#include "write_glb.h"
#include "write_ply.h"
#include "write_stl_ascii.h"
#include "write_stl_binary.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

// Refuses a scene no file can name: no parts, a part without a name, two of one name, a
// colour that is not finite.
void check_names(std::span<const core::Part> parts, const std::filesystem::path& path) {
  if (parts.empty()) throw core::OutputError(path.string() + ": no parts to write");
  std::set<std::string> names;
  for (const core::Part& part : parts) {
    if (part.name.empty()) throw core::OutputError(path.string() + ": a part has no name");
    if (!names.insert(part.name).second)
      throw core::OutputError(path.string() + ": two parts are named '" + part.name + "'");
    if (!part.color.allFinite()) throw core::OutputError("part '" + part.name + "': colour is not finite");
  }
}

// The parts as a file may hold them (remove_degenerate_triangles): `parts` itself when nothing is
// to be removed (the common case: a copy of a large mesh costs more than writing its STL),
// else cleaned copies kept in `copies`. Throws core::OutputError for refused geometry.
std::span<const core::Part> prepared(std::span<const core::Part> parts, std::vector<core::Part>& copies) {
  bool clean = true;
  for (const core::Part& part : parts) clean = has_nothing_to_remove(part.mesh, part.name) && clean;
  if (!clean) {
    copies.reserve(parts.size());
    for (const core::Part& part : parts)
      copies.push_back({part.name, remove_degenerate_triangles(part.mesh, part.name), part.color});
  }
  const std::span<const core::Part> ready = clean ? parts : std::span<const core::Part>(copies);
  for (const core::Part& part : ready)
    if (part.mesh.empty()) throw core::OutputError("part '" + part.name + "': no triangle to write");
  return ready;
}

// OBJ + MTL through assimp (the only format still written by it).
void write_obj(std::span<const core::Part> parts, const std::filesystem::path& path, core::AtomicOutput& out) {
  const auto scene = make_assimp_scene(parts, root_name(parts, path), file_units_per_millimetre(MeshFormat::obj));
  std::string failure;  // declared before the exporter: its streams report here as they close
  Assimp::Exporter exporter;
  exporter.SetIOHandler(new StagingIOSystem(out, failure));  // the exporter owns and deletes it
  const bool exported = exporter.Export(scene.get(), "obj", path.string()) == AI_SUCCESS;
  if (!failure.empty()) throw core::OutputError(failure);
  if (!exported)
    throw core::OutputError(path.string() + ": " +
                      (*exporter.GetErrorString() ? exporter.GetErrorString() : "assimp failed without a message"));
}

}  // namespace

std::size_t write_mesh(std::span<const core::Part> parts, const std::filesystem::path& path, MeshFormat f,
                       core::AtomicOutput& out) {
  check_names(parts, path);
  if (f == MeshFormat::step) throw core::OutputError(path.string() + ": STEP is written from exact solids (cad::write_step), not from a mesh");
  // Binary STL judges each triangle as it writes it: one pass over the mesh, not two.
  if (f == MeshFormat::stl_binary) return write_stl_binary(parts, out.temporary_for(path), path);
  // One STL solid a part, named after it.
  if (f == MeshFormat::stl_ascii) return write_stl_ascii(parts, out.temporary_for(path), path);
  std::vector<core::Part> copies;
  const std::span<const core::Part> ready = prepared(parts, copies);
  switch (f) {
    case MeshFormat::threemf: write_3mf(ready, out.temporary_for(path), path); break;
    case MeshFormat::ply: write_ply(ready, out.temporary_for(path), path); break;
    case MeshFormat::glb: write_glb(ready, root_name(ready, path), out.temporary_for(path), path); break;
    default: write_obj(ready, path, out); break;
  }
  std::size_t triangles = 0;
  for (const core::Part& p : ready) triangles += p.mesh.triangle_count();
  return triangles;
}

std::size_t write_mesh(std::span<const core::Part> parts, const std::filesystem::path& path, MeshFormat f) {
  core::AtomicOutput out;
  const std::size_t triangles = write_mesh(parts, path, f, out);
  out.commit();  // throws core::OutputError, as every other failed write
  return triangles;
}

}  // namespace screwmesh::export_
