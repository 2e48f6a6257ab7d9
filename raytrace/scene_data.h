#pragma once
// Internal: the Embree side of a Scene and the tables the integrator shades with.
#include <embree3/rtcore.h>

#include <cstdint>
#include <string>
#include <vector>

#include "screwmesh/raytrace/device.h"
#include "screwmesh/raytrace/scene.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

struct Device::Impl {
  RTCDevice handle = nullptr;
  std::string config;
  int packet_width = 4;
  std::string isa;  // Device::isa()
  ~Impl();
};

// Throws core::Error (internal) naming `what` if Embree reported an error on the device.
void check_embree(RTCDevice device, const char* what);

// One Embree geometry: a part, or all tubes together (triangles both).
struct SceneObject {
  bool is_tubes = false;
  std::vector<float> positions;               // 3 floats a vertex, as Embree has them
  std::vector<std::uint32_t> indices;         // 3 a triangle
  // 12 floats a triangle for measure_hit: its first corner a, unit normal n, and the gradients
  // of the barycentrics (u = ∇u · (p − a), v = ∇v · (p − a) on its plane).
  std::vector<float> planes;
  float color[3] = {0.7f, 0.7f, 0.7f};        // parts
  // Parts: the fraction of light the surface stops. Below 1 the camera sees through it (the
  // integrator shades each layer a camera ray crosses, front to back) and it casts no shadow
  // and no occlusion (an occlusion filter function lets those rays through it).
  float opacity = 1.0f;
  std::vector<float> corner_normals;          // parts: 9 floats a triangle, unit, outward
  // Tubes: each triangle approximates a segment (a cylinder about two points, or a ball about
  // one, whose two ends are then equal) of a polyline.
  std::vector<std::uint32_t> triangle_segment;  // primID → segment
  std::vector<std::uint32_t> segment_line;      // segment → index of the polyline
  std::vector<float> segment_ends;              // 6 floats a segment, its two axis points
  std::vector<float> segment_radius;            // per segment
  std::vector<float> line_colors;               // 3 floats a polyline
};

struct Scene::Impl {
  Device device;  // declared first: it outlives the scene built on it
  RTCScene scene = nullptr;
  std::vector<SceneObject> objects;  // indexed by geomID
  Bounds3 bounds;
  std::vector<Vec3> framing;
  std::size_t triangles = 0, segments = 0;

  // The identity the silhouette pass compares: each part and each polyline is its own object.
  std::uint32_t object_id(std::uint32_t geom_id, std::uint32_t prim_id) const {
    const SceneObject& o = objects[geom_id];
    return o.is_tubes ? 0x40000000u + o.segment_line[o.triangle_segment[prim_id]] : geom_id;
  }
  explicit Impl(Device d) : device(std::move(d)) {}
  int packet_width() const { return device.packet_width(); }
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
  }
};

}  // namespace screwmesh::raytrace
