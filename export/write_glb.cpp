#include "write_glb.h"

#include <string>

#include "glb_builder.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

void write_glb(std::span<const core::Part> parts, const std::string& root_name, const std::filesystem::path& file,
               const std::filesystem::path& shown) {
  GlbBuffers b;
  GlbScene scene;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    scene.materials.push_back(glb_material(parts[i]));
    scene.meshes.push_back({{"name", parts[i].name}, {"primitives", GlbJson::array({glb_primitive(parts[i].mesh, int(i), b)})}});
    scene.nodes.push_back({{"name", parts[i].name}, {"mesh", i}});
  }
  write_glb_container(glb_dump(glb_document(root_name, nullptr, scene, b)), b.bin(), file, shown);
}

}  // namespace screwmesh::export_
