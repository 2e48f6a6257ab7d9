#pragma once
// Internal: the technical-figure integrator. One packet of camera samples in, their radiance
// out: a soft key light with shadows, ambient occlusion and a little sky light on per-part
// colours; what is missed is the background.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "scene_data.h"
#include "screwmesh/raytrace/camera.h"
#include "screwmesh/raytrace/render.h"
#include "screwmesh/raytrace/sampler.h"
#include "lanes.h"
#include "tracer.h"

namespace screwmesh::raytrace {

// Where a ray meets triangle `prim` of an object: the point, the unit geometric normal (of the
// triangle's winding) and Embree's barycentrics (p = (1 − u − v) v0 + u v1 + v v2). Embree
// names the triangle hit; measuring the hit here, in the same arithmetic whatever Embree's
// instruction set, makes the picture a function of which triangle is hit only: Embree's own t,
// u, v and Ng round differently with and without FMA, enough to flip a line or shadow sample.
// One division: the triangle's plane and barycentric gradients are tabled (SceneObject::planes).
struct TriangleHit {
  Vec3f p, ng;
  float u, v;
};
inline TriangleHit measure_hit(const SceneObject& o, unsigned prim, Vec3f org, Vec3f dir, float t_embree) {
  const float* f = &o.planes[12 * prim];  // a, unit normal, ∇u, ∇v
  const Vec3f ng{f[3], f[4], f[5]};
  const float denom = ng.x * dir.x + ng.y * dir.y + ng.z * dir.z;
  const float ao = ng.x * (f[0] - org.x) + ng.y * (f[1] - org.y) + ng.z * (f[2] - org.z);
  const float tt = denom != 0.0f ? ao / denom : t_embree;  // edge-on: Embree's word
  TriangleHit h;
  h.p = {org.x + tt * dir.x, org.y + tt * dir.y, org.z + tt * dir.z};
  const Vec3f ap{h.p.x - f[0], h.p.y - f[1], h.p.z - f[2]};
  h.u = std::clamp(ap.x * f[6] + ap.y * f[7] + ap.z * f[8], 0.0f, 1.0f);
  h.v = std::clamp(ap.x * f[9] + ap.y * f[10] + ap.z * f[11], 0.0f, 1.0f - h.u);
  h.ng = ng;
  return h;
}

// A hit p on tube segment `segment` moved onto the tube's exact surface and lifted off it by
// `lift`; its outward normal in n. The tubes are drawn as inscribed polygons (tube_mesh.h):
// shading from the exact surface hides the facets, and a shadow ray from just outside it
// cannot hit its own tube.
inline Vec3f on_tube(const SceneObject& o, std::uint32_t segment, Vec3f p, float lift, Vec3f& n) {
  const float* e = &o.segment_ends[6 * segment];
  const Vec3f ab{e[3] - e[0], e[4] - e[1], e[5] - e[2]}, ap{p.x - e[0], p.y - e[1], p.z - e[2]};
  const float len2 = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
  const float t = len2 > 0 ? std::clamp((ap.x * ab.x + ap.y * ab.y + ap.z * ab.z) / len2, 0.0f, 1.0f) : 0.0f;
  // From the nearest point of the axis: the rounded ends are spheres about the end points.
  const Vec3f radial{ap.x - t * ab.x, ap.y - t * ab.y, ap.z - t * ab.z};
  const float len = std::sqrt(radial.x * radial.x + radial.y * radial.y + radial.z * radial.z);
  n = len > 0 ? Vec3f{radial.x / len, radial.y / len, radial.z / len} : Vec3f{0, 0, 1};
  const float r = o.segment_radius[segment] + lift;
  return {e[0] + t * ab.x + r * n.x, e[1] + t * ab.y + r * n.y, e[2] + t * ab.z + r * n.z};
}

// The smooth normal of triangle `prim` of a part at barycentric (u, v): its corner normals
// interpolated, not yet of unit length.
inline Vec3f corner_normal(const SceneObject& o, unsigned prim, float u, float v) {
  const float* cn = &o.corner_normals[9 * prim];
  const float w = 1.0f - u - v;
  return {w * cn[0] + u * cn[3] + v * cn[6], w * cn[1] + u * cn[4] + v * cn[7],
          w * cn[2] + u * cn[5] + v * cn[8]};
}

// Asks for the tables measure_hit and corner_normal will read of the triangles the packet hit:
// a hint, no effect on the picture. The renderer traces the next packet meanwhile.
template <int W>
void prefetch_hits(const Scene::Impl& scene, const IntersectPacket<W>& p) {
  const RTCRayHitNt<W>& rh = p.rayhit;
  for (int i = 0; i < W; ++i) {
    if (!p.valid[i] || rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
    const SceneObject& o = scene.objects[rh.hit.geomID[i]];
    const std::size_t prim = rh.hit.primID[i];
    __builtin_prefetch(&o.planes[12 * prim]);
    __builtin_prefetch(&o.planes[12 * prim + 11]);
    if (o.is_tubes) continue;
    __builtin_prefetch(&o.corner_normals[9 * prim]);
    __builtin_prefetch(&o.corner_normals[9 * prim + 8]);
  }
}

// Packets 0 … count − 1 traced one ahead of their use: fill(k, p) aims packet k's lanes, and
// use(k, p) runs once packet k + 1 is traced as well, so that the tables of what packet k hit
// (prefetch_hits) arrive during a traversal rather than while the shading waits for them.
template <int W, class Fill, class Use>
void trace_ahead(Tracer<W>& tracer, const Scene::Impl& scene, int count, Fill fill, Use use) {
  IntersectPacket<W> packets[2];
  const auto trace = [&](int k) {
    IntersectPacket<W>& p = packets[k % 2];
    fill(k, p);
    tracer.intersect(p, true, tracer.counts.camera);
    prefetch_hits<W>(scene, p);
  };
  if (count > 0) trace(0);
  for (int k = 0; k < count; ++k) {
    if (k + 1 < count) trace(k + 1);
    use(k, std::as_const(packets[k % 2]));
  }
}

// What the integrator knows of the surface each lane of a camera packet hit (zeros in the
// lanes that hit nothing).
template <int W>
struct SurfaceLanes {
  int hit[W];                 // 1 where the lane hit a surface
  Vec3Lanes<W> position;      // lifted off the surface along the geometric normal
  Vec3Lanes<W> normal;        // shading normal, facing the camera
  Vec3Lanes<W> albedo;
  Vec3Lanes<W> light_normal;  // the normal the key light must face (surface_at)
  float key[W];               // cosine toward the sampled key-light direction, 0 when facing away
  float opacity[W];           // of the surface hit (1 for tubes, opaque parts and misses)
  Vec3Lanes<W> beyond;        // just past the hit along the ray: where a ray through a see-through surface goes on
};

class Integrator {
 public:
  Integrator(const Scene::Impl& scene, const Camera& camera, const RenderOptions& options);

  // Shades the camera packet (already traced) with the lanes' samplers at sample `index`;
  // writes linear, premultiplied RGBA per lane (zero for invalid lanes). A lane that hits a
  // see-through surface goes on behind it, up to kMaxLayers surfaces deep: each layer's colour
  // composited front to back over what lies behind (over the background where nothing does).
  template <int W>
  void shade(Tracer<W>& tracer, const IntersectPacket<W>& camera, const BlockSamplers<W>& samplers,
             std::uint32_t index, float (*rgba)[4]) const;

  // The most surfaces a camera ray is shaded through; the last is taken as opaque.
  static constexpr int kMaxLayers = 8;

  // The dimensions of the sampler this integrator uses: the film position, the light, the
  // occlusion rays.
  static constexpr std::uint32_t kFilmDimension = 0, kLightDimension = 1, kOcclusionDimension = 2;

 private:
  // What shade() does, for every width; shade<W> is its entry compiled for W's instruction set
  // (integrator.cpp), and the helpers below are inlined into it so that they are too.
  template <int W>
  [[gnu::always_inline]] inline void shade_packet(Tracer<W>& tracer, const IntersectPacket<W>& camera,
                                                  const BlockSamplers<W>& samplers, std::uint32_t index,
                                                  float (*rgba)[4]) const;
  // The surfaces the valid lanes of `camera` hit into s (surface_at, lane by lane).
  template <int W>
  [[gnu::always_inline]] inline void surface(const IntersectPacket<W>& camera, SurfaceLanes<W>& s) const;
  // Lane i of the camera packet, which hit along `dir`: its albedo, shading normal and lifted
  // position into s, and the normal the light must face: the geometric normal facing the
  // camera, or for a tube its exact normal.
  template <int W>
  void surface_at(const RTCRayHitNt<W>& rh, int i, Vec3f dir, SurfaceLanes<W>& s) const;
  // The key light of every lane from its light sample `index`: a direction in the light's cone,
  // the cosine toward it (s.key), zero unless both the shading normal and the light normal face
  // it; and the lane's ray in `shadow` when it lights the lane and shadows are on (every other
  // lane off). All lanes at once.
  template <int W>
  [[gnu::always_inline]] inline void key_light(const SampleLanes<W>& samples, std::uint32_t index,
                                               SurfaceLanes<W>& s, OccludedPacket<W>& shadow) const;
  // The Blinn-Phong lobe of every hit lane toward the key light's centre.
  template <int W>
  [[gnu::always_inline]] inline void highlight(const RTCRayHitNt<W>& rh, const SurfaceLanes<W>& s,
                                               float* lobe) const;
  // One layer: the surfaces the valid lanes of `camera` hit (or the background), shaded, into
  // rgba; their opacity and where a ray through them goes on in s.
  template <int W>
  [[gnu::always_inline]] inline void shade_layer(Tracer<W>& tracer, const IntersectPacket<W>& camera,
                   const BlockSamplers<W>& samplers, std::uint32_t index, SurfaceLanes<W>& s,
                   float (*rgba)[4]) const;
  // The unoccluded fraction of the sky over each hit lane (1 without occlusion rays).
  template <int W>
  [[gnu::always_inline]] inline void ambient(Tracer<W>& tracer, const SurfaceLanes<W>& s, const SampleLanes<W>& samples,
               std::uint32_t index, float* unoccluded) const;

  // shade<8> on an AVX device and on an AVX2 one.
  void shade_avx(Tracer<8>& tracer, const IntersectPacket<8>& camera, const BlockSamplers<8>& samplers,
                 std::uint32_t index, float (*rgba)[4]) const;
  void shade_avx2(Tracer<8>& tracer, const IntersectPacket<8>& camera, const BlockSamplers<8>& samplers,
                  std::uint32_t index, float (*rgba)[4]) const;

  const Scene::Impl& scene_;
  RenderOptions options_;
  bool avx2_ = false;  // the device traces 8-wide packets in AVX2 (shade<8>)
  // SampleTurn::at of every sample index the render uses, made once: a packet of 4 lanes
  // would spend as much on the step's unit_circle as on its lanes' directions. Up to
  // kMaxTurns of them (extreme sample counts compute the rest).
  static constexpr std::size_t kMaxTurns = 1 << 16;
  std::vector<SampleTurn> turns_;
  SampleTurn turn_at(std::uint32_t index) const {
    return index < turns_.size() ? turns_[index] : SampleTurn::at(index);
  }
  Vec3f light_, light_t1_, light_t2_;  // toward the key light, world; and a basis around it
  float light_cap_;                    // 1 − cos of the light's angular radius
  float ao_distance_, epsilon_;
  float background_[4];
};

}  // namespace screwmesh::raytrace
