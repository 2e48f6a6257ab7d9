// GJK distance (Gilbert, Johnson and Keerthi 1988) on the Minkowski difference p − q of the cores,
// with the closest point of each simplex found by trying its faces (at most 15) instead of
// Johnson's recursive sub-algorithm: simpler, and exact enough for simplices of ≤ 4 points.
#include "screwmesh/geom/convex_distance.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/LU>

namespace screwmesh::geom {
namespace {

struct Simplex {
  std::array<Vec3, 4> point;
  int size = 0;
};

// The point of the convex hull of s nearest the origin; s shrinks to the face that holds it.
// Each face's nearest point in its affine hull counts when its barycentric weights are ≥ 0;
// the least of those is the hull's nearest point.
Vec3 nearest_to_origin(Simplex& s) {
  double best = INFINITY;
  Vec3 best_point = s.point[0];
  int best_mask = 1;
  for (int mask = 1; mask < (1 << s.size); ++mask) {
    std::array<int, 4> idx{};
    int n = 0;
    for (int i = 0; i < s.size; ++i)
      if (mask & (1 << i)) idx[n++] = i;
    const Vec3& p0 = s.point[idx[0]];
    Vec3 x = p0;
    bool inside = true;
    if (n > 1) {
      // Fixed maximum sizes: no allocation in the inner loop of the sweep.
      using Edges = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3>;
      using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
      using Weights = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
      Edges e(3, n - 1);
      for (int k = 1; k < n; ++k) e.col(k - 1) = s.point[idx[k]] - p0;
      const Gram g = e.transpose() * e;
      const Eigen::FullPivLU<Gram> lu(g);
      if (lu.rank() < n - 1) continue;  // a degenerate face: its sub-faces cover it
      const Weights mu = lu.solve(Weights(-(e.transpose() * p0)));
      const double lambda0 = 1.0 - mu.sum();
      inside = lambda0 >= -1e-12 && (mu.array() >= -1e-12).all();
      x = p0 + e * mu;
    }
    if (inside && x.squaredNorm() < best) {
      best = x.squaredNorm();
      best_point = x;
      best_mask = mask;
    }
  }
  Simplex kept;
  for (int i = 0; i < s.size; ++i)
    if (best_mask & (1 << i)) kept.point[kept.size++] = s.point[i];
  s = kept;
  return best_point;
}

}  // namespace

ConvexDistance convex_distance(const ConvexPart& p, const ConvexPart& q, double tolerance) {
  const double margin = p.margin() + q.margin();
  auto support = [&](const Vec3& d) { return Vec3(p.support(d) - q.support(-d)); };
  Simplex s;
  Vec3 v = support(q.centre() - p.centre());
  s.point[s.size++] = v;
  double lower = 0.0;
  for (int iteration = 0; iteration < 64; ++iteration) {
    const double dist = v.norm();
    if (dist < 1e-12) return {0.0, 0.0};  // the cores meet
    const Vec3 w = support(-v);
    // Every point x of p − q has x·v ≥ w·v: the distance is at least w·v / |v|.
    lower = std::max(lower, w.dot(v) / dist);
    if (dist - lower <= tolerance || s.size == 4) break;
    bool repeated = false;
    for (int i = 0; i < s.size; ++i) repeated |= (s.point[i] - w).squaredNorm() < 1e-24;
    if (repeated) break;
    s.point[s.size++] = w;
    v = nearest_to_origin(s);
    if (s.size == 4) return {0.0, 0.0};  // the origin is inside the tetrahedron
  }
  // 1e-7: what a support point along an axis may lose to rounding (convex_part.cpp).
  return {std::max(0.0, lower - margin - 1e-7), std::max(0.0, v.norm() - margin)};
}

}  // namespace screwmesh::geom
