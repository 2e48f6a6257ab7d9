#pragma once
// Scene: what a figure shows — the coloured parts (the same TriangleMesh values the export
// writes) and coloured lines (axes, generators, common normals: the papers' LINEPLOT3 pictures)
// drawn as round tubes — built once into Embree's acceleration structure.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "screwmesh/core/part.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/raytrace/device.h"

namespace screwmesh::raytrace {

using geom::Vec3;

// A polyline drawn as a round tube of constant radius with rounded ends.
struct Polyline {
  std::vector<Vec3> points;                 // at least 2, world units
  Vec3 color = Vec3(0.12, 0.12, 0.12);      // linear RGB in [0, 1]
  double radius = 0;                        // world units; 0: automatic, see Scene
  std::string label;                        // the line's name in the figure (Pango markup); empty: none
};

// An axis-aligned box; empty when lo > hi.
struct Bounds3 {
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  void extend(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  bool empty() const { return (lo.array() > hi.array()).any(); }
  double diagonal() const { return empty() ? 0.0 : (hi - lo).norm(); }
  Vec3 center() const { return 0.5 * (lo + hi); }
};

class Scene {
 public:
  // parts: meshes with colours; lines: tubes. A line of radius 0 gets the automatic radius,
  // 0.3 % of the bounding-box diagonal of the whole scene. Triangle corners whose faces meet at
  // less than smooth_angle_deg are shaded smooth, sharper edges stay sharp.
  // Throws InputError("parts[i]…" / "lines[i]…") for non-finite coordinates, out-of-range
  // indices, lines with fewer than 2 points or a negative radius, colours outside [0, 1].
  // The scene is built on `device`, whose instruction set traces it.
  // opacity: per part (empty: every part opaque), in (0, 1]; a part below 1 is see-through:
  // what lies behind it shows, and it casts neither shadow nor occlusion.
  // InputError("opacity[i]") outside (0, 1], InputError("opacity") for a count other than the parts'.
  explicit Scene(std::vector<core::Part> parts, std::vector<Polyline> lines = {},
                 double smooth_angle_deg = 35.0, const Device& device = Device::process(),
                 const std::vector<double>& opacity = {});
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  const Bounds3& bounds() const;
  // The points whose extent the camera frames: mesh vertices and the tubes' extreme points.
  const std::vector<Vec3>& framing_points() const;
  std::size_t triangle_count() const;
  std::size_t segment_count() const;

  struct Impl;  // Embree handles and shading tables (raytrace/scene_data.h)
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace screwmesh::raytrace
