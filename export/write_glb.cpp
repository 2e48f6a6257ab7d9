#include "write_glb.h"

#include <cmath>
#include <string>
#include <vector>

#include "glb_builder.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

std::string gltf_json(std::span<const core::Part> parts, const std::string& root_name, GlbBuffers& b) {
  std::vector<std::string> nodes, meshes, materials;
  std::string children;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string id = std::to_string(i);
    materials.push_back(glb_material(parts[i]));
    meshes.push_back("{\"name\":" + glb_quoted(parts[i].name) + ",\"primitives\":[" +
                     glb_primitive(parts[i].mesh, int(i), b) + "]}");
    nodes.push_back("{\"name\":" + glb_quoted(parts[i].name) + ",\"mesh\":" + id + "}");
    if (i) children += ',';
    children += std::to_string(i + 1);
  }
  // −90° about +X carries the model's +Z (up) to glTF's +Y.
  const std::string half = glb_number(std::sqrt(0.5));
  nodes.insert(nodes.begin(), "{\"name\":" + glb_quoted(root_name) + ",\"rotation\":[-" + half + ",0,0," + half +
                                  "],\"children\":[" + children + "]}");
  return "{\"asset\":{\"version\":\"2.0\",\"generator\":\"screwmesh\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
         "\"nodes\":" + GlbBuffers::list(nodes) + ",\"meshes\":" + GlbBuffers::list(meshes) +
         ",\"materials\":" + GlbBuffers::list(materials) + "," + b.json_members() + "}";
}

}  // namespace

void write_glb(std::span<const core::Part> parts, const std::string& root_name, const std::filesystem::path& file,
               const std::filesystem::path& shown) {
  GlbBuffers b;
  write_glb_container(gltf_json(parts, root_name, b), b.bin(), file, shown);
}

}  // namespace screwmesh::export_
