#pragma once
// Internal: the technical-figure integrator. One packet of camera samples in, their radiance
// out: a soft key light with shadows, ambient occlusion and a little sky light on per-part
// colours; what is missed is the background.
#include "scene_data.h"
#include "screwmesh/raytrace/camera.h"
#include "screwmesh/raytrace/render.h"
#include "screwmesh/raytrace/sampler.h"
#include "tracer.h"

namespace screwmesh::raytrace {

struct Vec3f {
  float x, y, z;
};

class Integrator {
 public:
  Integrator(const Scene::Impl& scene, const Camera& camera, const RenderOptions& options);

  // Shades the camera packet (already traced) with the lanes' samplers at sample `index`;
  // writes linear, premultiplied RGBA per lane (zero for invalid lanes).
  void shade(Tracer& tracer, IntersectPacket& camera, const PixelSampler* samplers,
             std::uint32_t index, float (*rgba)[4]) const;

  // The dimensions of the sampler this integrator uses: 0 the film position, 1 the light,
  // 2 the occlusion rays.
  static constexpr std::uint32_t kFilmDimension = 0;

 private:
  const Scene::Impl& scene_;
  RenderOptions options_;
  Vec3f light_, light_t1_, light_t2_;  // toward the key light, world; and a basis around it
  float light_tan_;                    // tangent of the light's angular radius
  float ao_distance_, epsilon_;
  float background_[4];
};

}  // namespace screwmesh::raytrace
