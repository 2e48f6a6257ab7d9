#pragma once
// Private to screwmesh_export: what screwmesh reads of a 3MF model part (3MF core specification
// chapters 3-4: resources, objects, meshes, components, build, and the materials extension's
// base and colour groups), parsed tag by tag and checked.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "read_limits.h"
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {

struct ThreeMfComponent {
  std::uint64_t object = 0;
  geom::Mat4 transform = geom::Mat4::Identity();  // column vectors: p' = transform · p
};

struct ThreeMfObject {
  std::string name;                      // decoded; empty when absent
  core::TriangleMesh mesh;               // in model units
  std::vector<ThreeMfComponent> components;
  std::int64_t pid = -1, pindex = 0;     // property group and entry; pid −1 when absent
};

struct ThreeMfModel {
  double millimetres_per_unit = 1.0;
  std::map<std::uint64_t, ThreeMfObject> objects;
  std::map<std::uint64_t, std::vector<geom::Vec3>> colours;  // basematerials / colorgroup by id
  std::vector<ThreeMfComponent> build;                         // the build items
};

// The model in text. Throws core::InputError(where, why): no <model> root, an unknown unit, a
// malformed number or transform, a triangle index out of its object's vertices, a duplicate
// object id, a limit reached (vertices, triangles).
ThreeMfModel parse_3mf_model(std::string_view text, const std::string& where, const ReadLimits& limits);

}  // namespace screwmesh::export_
