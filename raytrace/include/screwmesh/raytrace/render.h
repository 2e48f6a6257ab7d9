#pragma once
// render: the whole picture of a scene through a camera — tiles traced in parallel (TBB), each
// camera sample shaded by the technical-figure integrator (soft key light with shadows, ambient
// occlusion, per-part colours), silhouette and crease lines, resolved into an 8-bit image.
#include <cstdint>
#include <functional>

#include "screwmesh/raytrace/camera.h"
#include "screwmesh/raytrace/image.h"
#include "screwmesh/raytrace/scene.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

enum class Background { white, transparent };

struct RayLog;  // internal (raytrace/ray_log.h): every ray packet of a render, for the benchmark

struct RenderOptions {
  int width = 1200, height = 900;  // pixels
  int samples_per_pixel = 4;       // camera samples a pixel (stratified, anti-aliasing)
  std::uint64_t seed = 1;          // the image is a function of the seed only
  int threads = 0;                 // 0: every hardware thread
  Background background = Background::white;

  bool shadows = true;               // shadow rays toward the key light
  // Shadow rays (light directions) per camera sample. 4 (16 a pixel at 4 samples) keeps the
  // soft shadows' penumbra smooth: its grain (tests/raytrace/test_shading_noise.cpp) falls from
  // 6.4 levels with 1 to 2.1.
  int shadow_samples = 4;
  double light_radius_deg = 6.0;     // angular radius of the key light: soft shadow edges
  // Direction toward the key light in camera coordinates (right, up, toward the eye): upper
  // left, in front, so that every view is lit alike.
  Vec3 light_direction = Vec3(-0.5, 0.7, 0.6);
  int ao_samples = 4;                // ambient-occlusion rays per camera sample; 0: none (4: grain 1.1 → 0.7 levels against 2)
  double ao_radius = 0.06;           // occlusion distance, fraction of the scene's diagonal

  bool silhouettes = true;           // outlines where an object ends or overlaps another
  bool creases = true;               // lines where a surface folds by more than crease_angle
  double crease_angle_deg = 50.0;
  Vec3 line_color = Vec3(0.08, 0.08, 0.08);  // linear RGB

  // Hears the fraction of the image done (0…1) after every tile, on the render's worker
  // threads, possibly two at once and not necessarily in order: it must be thread-safe and
  // quick. 1 comes from the last tile done. Empty: nobody listens. The engine draws nothing
  // itself; a caller that wants a progress bar draws it from here.
  std::function<void(double fraction)> progress;
  RayLog* ray_log = nullptr;
};

struct RenderStats {
  double seconds = 0;                 // wall time of the tracing and shading
  std::uint64_t camera_rays = 0;      // including the edge-detection rays
  std::uint64_t shadow_rays = 0;
  std::uint64_t occlusion_rays = 0;
  int packet_width = 0;               // lanes of the packets traced (the device's native width)
  std::uint64_t rays() const { return camera_rays + shadow_rays + occlusion_rays; }
};

// The image of `scene` seen by `camera` (whose aspect should be width / height).
// Throws InputError for a size or sample count out of range.
Image render(const Scene& scene, const Camera& camera, const RenderOptions& options,
             RenderStats* stats = nullptr);

}  // namespace screwmesh::raytrace
