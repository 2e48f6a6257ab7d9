#pragma once
// Private to screwmesh_export: the name of the root node of a file that keeps parts as nodes under
// one root (OBJ's scene through assimp, glb, the motion glb).
#include <filesystem>
#include <span>
#include <string>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// The file's stem, unless a part has that name: then the stem + "-scene" (readers rename one of
// two equal node names, and a part would not keep its own).
std::string root_name(std::span<const core::Part> parts, const std::filesystem::path& path);

}  // namespace screwmesh::export_
