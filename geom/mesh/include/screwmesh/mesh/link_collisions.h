#pragma once
// link_collisions: interpenetration of Bennett link parts at a pose, and the input angles θ over
// which the assembly turns without the links colliding.
#include <array>
#include <functional>
#include <vector>

#include "screwmesh/mesh/bennett_link_parts.h"

namespace screwmesh::mesh {

// The pairs (i, j), i < j, of links whose solids intersect (exact predicates, CGAL
// Polygon_mesh_processing::do_intersect with volume tests; a link that is not a valid solid
// collides with everything).
std::vector<std::array<int, 2>> colliding_links(const std::array<core::TriangleMesh, 4>& links);

// The joint axes (world, input unit) of the linkage at input angle θ (radians); called from
// several threads at once.
using JointAxesAt = std::function<std::array<geom::Line, 4>(double theta)>;

struct ThetaSweep {
  std::vector<double> theta;                      // the samples (radians): θ_k = begin + k (end − begin)/(n − 1),
                                                  // or begin + 2π k / n on a full turn
  std::vector<char> collision_free;               // per sample
  std::vector<std::array<double, 2>> free_ranges; // maximal runs of collision-free samples [θ_a, θ_b]
  bool full_turn = false;                         // a full sweep of 2π with every sample free
};

// Samples θ over [begin, end] (radians; samples ≥ 2), poses the parts with axes_at(θ) and tests
// every pair of links. When [begin, end] is a full turn, a free run across the seam is reported
// once, with θ_b past 2π. Throws core::InputError naming "samples" (< 2) or "end" (not > begin).
ThetaSweep collision_free_theta(const BennettLinkParts& parts, const JointAxesAt& axes_at, int samples,
                                double begin = 0.0, double end = 2 * M_PI);

}  // namespace screwmesh::mesh
