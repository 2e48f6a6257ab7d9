#pragma once
// Seeded random inputs for property tests: rotations, transforms, lines.
#include <random>

#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::test {

using geom::Vec3;

struct RandomGeometry {
  std::mt19937_64 rng;
  explicit RandomGeometry(std::uint64_t seed) : rng(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  Vec3 vec(double scale) { return {uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)}; }
  // Uniform on the unit sphere.
  Vec3 unit() {
    std::normal_distribution<double> n;
    Vec3 v(n(rng), n(rng), n(rng));
    return v.normalized();
  }
  // A uniformly distributed rotation (random unit quaternion).
  geom::Mat3 rotation() {
    std::normal_distribution<double> n;
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    return q.normalized().toRotationMatrix();
  }
  geom::RigidTransform transform(double scale) { return {rotation(), vec(scale)}; }
  geom::Line line(double scale) { return geom::Line::from_point_direction(vec(scale), unit()); }
};

}  // namespace screwmesh::test
