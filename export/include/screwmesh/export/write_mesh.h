#pragma once
// write_mesh: one mesh file of several parts (the assembly), in one of the MeshFormats.
#include <filesystem>
#include <span>

#include "screwmesh/export/atomic_output.h"
#include "screwmesh/export/mesh_format.h"
#include "screwmesh/geom/triangle_mesh.h"

namespace screwmesh::io {

// Writes parts to path in format f, lengths in millimetres (glTF: metres, file_units_per_millimetre).
// OBJ, glTF and 3MF keep one named node, mesh and material colour per part; STL and PLY hold their
// union. Triangles repeating an index are dropped first (remove_degenerate_triangles). Every
// STL facet normal is the normal of the facet's own stored corners: binary STL is written here
// (50-byte records; assimp's stlb path cost 20-30 times the plain write), ASCII STL by assimp
// from a vertex triple per facet (its STL writer averages the vertex normals of a facet); OBJ, PLY and glTF get
// angle-weighted vertex normals split at creases of more than 30°; 3MF has no normals. OBJ also
// writes path with extension .mtl. Staged into `out`: nothing appears until out.commit().
// Returns the number of triangles written. Throws ExportError: empty or duplicate part names, no
// parts, degenerate geometry, write failure.
std::size_t write_mesh(std::span<const geom::Part> parts, const std::filesystem::path& path, MeshFormat f,
                       AtomicOutput& out);

// The same, committed at once: on failure neither a partial file nor a temporary is left.
std::size_t write_mesh(std::span<const geom::Part> parts, const std::filesystem::path& path, MeshFormat f);

}  // namespace screwmesh::io
