#pragma once
// Internal: silhouette and crease lines. Camera rays through the pixel corners find what each
// corner sees; a pixel is on a line where its diagonally opposite corners disagree — another
// object, a depth jump off the tangent plane (silhouette), or a fold sharper than the crease
// angle. Each disagreeing diagonal covers half the pixel: a boundary crossing the pixel through
// the middle covers it fully, one cutting a corner covers half, which anti-aliases the lines.
#include "integrator.h"

namespace screwmesh::raytrace {

class EdgeDetector {
 public:
  EdgeDetector(const Scene::Impl& scene, const Camera& camera, const RenderOptions& options);

  bool enabled() const { return silhouettes_ || creases_; }
  // Line coverage in [0, 1] of the pixels [x0, x1) × [y0, y1), row by row, into coverage.
  template <int W>
  void tile(Tracer<W>& tracer, int x0, int y0, int x1, int y1, float* coverage) const;

 private:
  struct Corner {
    std::uint32_t id;  // object id, kNothing where the ray escapes
    float depth;       // along the camera's forward axis
    Vec3f p, ng, ns;   // hit point, geometric and shading normal (facing the camera)
  };
  float discontinuity(const Corner& a, const Corner& b) const;
  // What the corner ray of lane i saw.
  template <int W>
  Corner corner(const RTCRayHitNt<W>& rh, int i) const;

  const Scene::Impl& scene_;
  const Camera& camera_;
  int width_, height_;
  bool silhouettes_, creases_;
  float cos_crease_;
  float pixel_per_depth_, pixel_constant_;  // world size of a pixel: constant + per_depth·depth
};

}  // namespace screwmesh::raytrace
