#include "root_name.h"

#include <algorithm>

namespace screwmesh::export_ {

std::string root_name(std::span<const core::Part> parts, const std::filesystem::path& path) {
  std::string root = path.stem().string();
  if (std::ranges::any_of(parts, [&](const core::Part& p) { return p.name == root; })) root += "-scene";
  return root;
}

}  // namespace screwmesh::export_
