// Tube tessellation: cylinders and balls, fine enough that the silhouette reads as round.
#include "tube_mesh.h"

#include <algorithm>
#include <cmath>
#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

namespace {

constexpr int kSides = 32;        // the polygon's error is r (1 − cos(π/32)) = 0.5 % of r
constexpr int kBallRings = 16;
constexpr double kRingSpacing = 4.0;  // radii between the rings of a cylinder

using geom::Vec3;

std::uint32_t add_vertex(TubeTriangles& t, const Vec3& p) {
  for (int j = 0; j < 3; ++j) t.vertices.push_back(float(p[j]));
  return std::uint32_t(t.vertices.size() / 3 - 1);
}

void add_triangle(TubeTriangles& t, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                  std::uint32_t segment) {
  t.indices.insert(t.indices.end(), {a, b, c});
  t.segment.push_back(segment);
}

// A unit vector perpendicular to unit n, and a third completing the frame (Duff et al. 2017).
void orthonormal_basis(const Vec3& n, Vec3& t1, Vec3& t2) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z()), b = n.x() * n.y() * a;
  t1 = Vec3(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  t2 = Vec3(b, sign + n.y() * n.y() * a, -n.y());
}

}  // namespace

void append_cylinder(TubeTriangles& t, const Vec3& a, const Vec3& b, double r, std::uint32_t segment) {
  const Vec3 axis = b - a;
  if (!(axis.norm() > 0)) return;
  Vec3 u, v;
  orthonormal_basis(axis.normalized(), u, v);
  // Rings every few radii: a triangle as long as the tube would have a box as big as the scene,
  // and every ray would visit it.
  const int rings = 1 + int(std::min(std::ceil(axis.norm() / (kRingSpacing * r)), 4096.0));
  const std::uint32_t first = std::uint32_t(t.vertices.size() / 3);
  for (int i = 0; i < rings; ++i) {
    const Vec3 centre = a + (double(i) / (rings - 1)) * axis;
    for (int k = 0; k < kSides; ++k) {
      const double phi = 2 * M_PI * k / kSides;
      add_vertex(t, centre + r * (std::cos(phi) * u + std::sin(phi) * v));
    }
  }
  const auto at = [&](int i, int k) { return first + std::uint32_t(i * kSides + k % kSides); };
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < kSides; ++k) {
      add_triangle(t, at(i, k), at(i, k + 1), at(i + 1, k + 1), segment);
      add_triangle(t, at(i, k), at(i + 1, k + 1), at(i + 1, k), segment);
    }
}

void append_ball(TubeTriangles& t, const Vec3& c, double r, std::uint32_t segment) {
  const std::uint32_t north = add_vertex(t, c + r * Vec3::UnitZ());
  for (int i = 1; i < kBallRings; ++i) {
    const double th = M_PI * i / kBallRings;
    for (int j = 0; j < kSides; ++j) {
      const double ph = 2 * M_PI * j / kSides;
      add_vertex(t, c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  const std::uint32_t south = add_vertex(t, c - r * Vec3::UnitZ());
  const auto ring = [&](int i, int j) { return north + 1 + std::uint32_t((i - 1) * kSides + j % kSides); };
  for (int j = 0; j < kSides; ++j) {
    add_triangle(t, north, ring(1, j), ring(1, j + 1), segment);
    for (int i = 1; i + 1 < kBallRings; ++i) {
      add_triangle(t, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), segment);
      add_triangle(t, ring(i, j), ring(i + 1, j + 1), ring(i, j + 1), segment);
    }
    add_triangle(t, south, ring(kBallRings - 1, j + 1), ring(kBallRings - 1, j), segment);
  }
}

}  // namespace screwmesh::raytrace
