#pragma once
// Internal: the Embree side of a Scene and the tables the integrator shades with.
#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "screwmesh/raytrace/scene.h"

namespace screwmesh::raytrace {

// The process's one Embree device. No "threads=" in its config: that would cap TBB for the
// whole process (STACK.md); the renderer limits its threads with a task_arena instead.
RTCDevice embree_device();
// Throws std::runtime_error naming `what` if Embree reported an error on the device.
void check_embree(const char* what);

// One Embree geometry: a part (triangles) or all tubes together (round linear curves).
struct SceneObject {
  bool is_tubes = false;
  float color[3] = {0.7f, 0.7f, 0.7f};        // parts
  std::vector<float> corner_normals;          // parts: 9 floats a triangle, unit, outward
  std::vector<std::uint32_t> segment_line;    // tubes: primID → index of the polyline
  std::vector<float> line_colors;             // tubes: 3 floats a polyline
};

struct Scene::Impl {
  RTCScene scene = nullptr;
  std::vector<SceneObject> objects;  // indexed by geomID
  Bounds3 bounds;
  std::vector<Vec3> framing;
  std::size_t triangles = 0, segments = 0;

  // The identity the silhouette pass compares: each part and each polyline is its own object.
  std::uint32_t object_id(std::uint32_t geom_id, std::uint32_t prim_id) const {
    const SceneObject& o = objects[geom_id];
    return o.is_tubes ? 0x40000000u + o.segment_line[prim_id] : geom_id;
  }
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
  }
};

}  // namespace screwmesh::raytrace
