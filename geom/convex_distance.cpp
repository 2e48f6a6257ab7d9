// GJK distance (Gilbert, Johnson and Keerthi 1988) on the Minkowski difference p − q of the cores,
// with the closest point of each simplex found by trying its faces (at most 15) instead of
// Johnson's recursive sub-algorithm: simpler, and exact enough for simplices of ≤ 4 points.
#include "screwmesh/geom/convex_distance.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace screwmesh::geom {
namespace {

struct Simplex {
  std::array<Vec3, 4> point;
  int size = 0;
};

// The weights mu (of the edges e_k = p_k − p_0) of the point of the face's affine hull nearest
// the origin: the normal equations (Eᵀ E) mu = −Eᵀ p_0, solved in closed form for one, two or
// three edges (fixed sizes: this is the inner loop of every certified sweep). False when the face
// is degenerate (its Gram determinant below rounding of its entries): its sub-faces cover it.
bool affine_weights(const std::array<Vec3, 3>& e, int edges, const Vec3& p0, Eigen::Vector3d& mu) {
  constexpr double kRank = 1e-12;  // relative determinant below which the edges are dependent
  if (edges == 1) {
    const double g = e[0].squaredNorm();
    if (!(g > 0.0)) return false;
    mu[0] = -e[0].dot(p0) / g;
    return true;
  }
  if (edges == 2) {
    const double g00 = e[0].squaredNorm(), g11 = e[1].squaredNorm(), g01 = e[0].dot(e[1]);
    const double det = g00 * g11 - g01 * g01;
    if (!(det > kRank * g00 * g11)) return false;
    const double r0 = -e[0].dot(p0), r1 = -e[1].dot(p0);
    mu[0] = (r0 * g11 - r1 * g01) / det;
    mu[1] = (r1 * g00 - r0 * g01) / det;
    return true;
  }
  // Three edges span space: E mu = −p_0 directly (Cramer, by triple products).
  const Vec3 c12 = e[1].cross(e[2]);
  const double det = e[0].dot(c12);
  if (!(std::abs(det) > std::sqrt(kRank) * e[0].norm() * e[1].norm() * e[2].norm())) return false;
  mu[0] = -p0.dot(c12) / det;
  mu[1] = -e[0].dot(p0.cross(e[2])) / det;
  mu[2] = -e[0].dot(e[1].cross(p0)) / det;
  return true;
}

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
      std::array<Vec3, 3> e;
      for (int k = 1; k < n; ++k) e[k - 1] = s.point[idx[k]] - p0;
      Eigen::Vector3d mu = Eigen::Vector3d::Zero();
      if (!affine_weights(e, n - 1, p0, mu)) continue;
      double lambda0 = 1.0;
      for (int k = 0; k < n - 1; ++k) {
        lambda0 -= mu[k];
        inside = inside && mu[k] >= -1e-12;
        x += mu[k] * e[k];
      }
      inside = inside && lambda0 >= -1e-12;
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
