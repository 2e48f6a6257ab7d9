#pragma once
// Private to screwmesh_export (and the fuzz target): every mesh reader behind `screwmesh check`,
// on a file's bytes, chosen by the file's extension.
#include <string>
#include <string_view>
#include <vector>

#include "read_limits.h"
#include "read_obj.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// The extensions read_mesh_bytes reads, as it names them in its refusal.
inline constexpr std::string_view kReadableExtensions = ".stl, .ply, .obj, .glb, .3mf";

// The parts of the file whose bytes these are and whose lower-case extension is `extension`
// (".stl", ".ply", ".obj", ".glb", ".3mf"), `stem` naming the part of a file that holds one
// nameless mesh (STL, PLY) or unnamed faces (OBJ). Each part's exactly coincident vertices are
// welded and its unused ones dropped (STL stores three per facet; a closed solid reads back
// closed). Throws core::InputError(where, why) for another extension, a file its reader refuses,
// or no triangle at all.
std::vector<core::Part> read_mesh_bytes(std::string_view bytes, std::string_view extension, const std::string& stem,
                                        const std::string& where, const ReadLimits& limits, const ReadBeside& beside);

}  // namespace screwmesh::export_
