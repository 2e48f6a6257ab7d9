#pragma once
// Internal: the triangles that draw polylines as round tubes — a cylinder along each segment
// and a ball at each point (rounded ends, seamless joints). Triangles, not Embree's curves:
// Embree's triangle test is watertight and gives the same hits on every instruction set, its
// curve test does not (silhouettes of long thin tubes moved by a pixel between AVX2 and
// AVX-512). The shading uses the exact surface (integrator.h, on_tube), so the facets never
// show; the polygons are inscribed, so that exact surface lies just outside them.
#include <cstdint>
#include <vector>

#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

struct TubeTriangles {
  std::vector<float> vertices;        // x, y, z a vertex, world units
  std::vector<std::uint32_t> indices;  // 3 a triangle, counter-clockwise seen from outside
  std::vector<std::uint32_t> segment;  // per triangle: the segment it approximates

  std::size_t triangle_count() const { return segment.size(); }
};

// Appends a cylinder of radius r about a → b (open: the balls close it), for `segment`.
void append_cylinder(TubeTriangles& t, const geom::Vec3& a, const geom::Vec3& b, double r,
                     std::uint32_t segment);
// Appends a ball of radius r about c, for `segment` (a segment whose two ends are c).
void append_ball(TubeTriangles& t, const geom::Vec3& c, double r, std::uint32_t segment);

}  // namespace screwmesh::raytrace
