#pragma once
// write_part_files: one file per part of a scene, in several formats.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/export/mesh_format.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// One file written, for the run manifest (docs/cli.md: path, part, format, triangles).
struct WrittenFile {
  std::filesystem::path path;  // as written: dir / file_name(...)
  std::string part;            // the part's name
  MeshFormat format;
  std::size_t triangles;       // triangles in the file (after remove_degenerate_triangles)
};

// The file name of `stem` in format f: stem (characters other than letters, digits, '.', '_' and
// '-' replaced by '_') + "-ascii" for ASCII STL + extension(f). The .mtl of an OBJ is beside it.
std::string file_name(const std::string& stem, MeshFormat f);

// Writes each part alone to dir/file_name(part.name, f), for every f in formats (write_mesh); a
// file of several parts together is write_mesh's. The files are written in parallel (TBB); the
// list is in the order of formats, then of parts, whatever the threads.
// Staged in `out`: nothing appears until out.commit(). Throws core::OutputError (also when two files
// would get the same name).
std::vector<WrittenFile> write_part_files(std::span<const core::Part> parts, const std::filesystem::path& dir,
                                          std::span<const MeshFormat> formats, core::AtomicOutput& out);

}  // namespace screwmesh::export_
