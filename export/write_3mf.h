#pragma once
// Private to screwmesh_export: 3MF through lib3mf. assimp 5.2's 3MF writer prints 6 significant
// digits, writes no object names and garbles the display colours (and empties <build/> when the
// mesh hangs on the root node), so the 3MF consortium's library writes it instead.
#include <filesystem>
#include <span>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// Writes parts (already through remove_degenerate_triangles) to path: unit millimetre, one named
// mesh object per part with a base material of the part's colour, one build item per object.
// Throws core::OutputError naming `shown` (the final path; path may be its temporary).
void write_3mf(std::span<const core::Part> parts, const std::filesystem::path& path,
               const std::filesystem::path& shown);

}  // namespace screwmesh::export_
