#pragma once
// link_clearance: the input angles over which a Bennett linkage's links keep a gap between them,
// certified over whole intervals of the input angle θ, not at samples. On an interval of
// half-width h about θm, two convex pieces of different links are at least d(θm) − h V apart,
// where d is the GJK lower bound on their distance at θm and V bounds how fast any point of
// one piece moves relative to the other link: Σ over the joints between them of the joint's rate
// bound times the point's reach from that joint's axis. Where that does not clear the gap the
// interval is split, and where the pieces are nearer than the gap at θm, the θ within
// (gap − d) / V of θm are blocked for certain. This is the ε-δ scheme of Schröcker and Weber's
// guaranteed collision detection for toleranced motions, with the Bennett motion's exact rate
// bounds (eq. 2.4) as the tolerance.
#include <array>
#include <cstddef>
#include <vector>

#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/link_layout.h"

namespace screwmesh::geom {

// The least certified gap found: a lower bound on the distance between the two links over the
// free ranges, within `refine` of the least distance of their convex pieces (mm).
struct LeastClearance {
  double gap = INFINITY;       // mm
  double theta = 0.0;          // where (radians from the build pose)
  std::array<int, 2> links{};  // which two links (0…3)
};

struct LinkClearance {
  // Maximal θ ranges (radians from the build pose, in [0, 2π]; a range across the seam ends
  // past 2π) on which every two links keep at least the gap, certified.
  std::vector<std::array<double, 2>> free_ranges;
  bool full_turn = false;
  LeastClearance least;  // over free_ranges, the joints' own coaxial gaps aside
  // A pair of links that comes nearer than the gap somewhere, and where (radians), per pair.
  std::vector<std::array<int, 2>> blocking_links;
  std::vector<double> blocking_theta;
  std::size_t distance_queries = 0;  // GJK calls (work done)
  std::size_t undecided = 0;         // intervals below the resolution left uncertified (blocked)
};

struct LinkClearanceOptions {
  double gap = 0.3;          // mm: the clearance every two links keep
  double resolution = 1e-4;  // radians: the narrowest interval split further
  double refine = 0.01;      // mm: how close the least clearance is refined
};

// The certified free ranges of the links of `layout`, moved by `linkage` (lengths in mm, the
// layout's axes those of linkage.at(linkage.reference_angle)). Coaxial pieces of two links at
// their common joint (the ring round the mate's pin, the mate's boss and head) turn about that
// joint's axis, so their gaps (the radial and axial clearances) do not change and are not swept.
LinkClearance link_clearance(const BennettLinkage& linkage, const LinkLayout& layout,
                             const LinkClearanceOptions& options = {});

// The least distance (mm) of the convex pieces of each pair of links (pairs in the order (0,1),
// (1,2), (2,3), (3,0), (0,2), (1,3)) with link i moved by motions[i], coaxial joint pieces aside,
// planned once for a layout and measured at many poses; a pair farther than `enough` may
// report any value ≥ enough.
class LinkPairDistances {
 public:
  explicit LinkPairDistances(const LinkLayout& layout);
  std::array<double, 6> operator()(const std::array<RigidTransform, 4>& motions, double enough = INFINITY) const;

 private:
  static constexpr std::size_t kMaxPieces = 16;
  std::array<std::vector<ConvexPart>, 4> parts_;
  std::array<std::vector<std::array<int, 2>>, 6> pieces_;
};

// The rigid motion that carries link i of the layout from the build pose to the pose with the given
// joint axes (mm): the frame of (axis i, axis i+1) there times the inverse of the frame at the build pose.
RigidTransform link_motion(const std::array<Line, 4>& build_axes, int link, const std::array<Line, 4>& axes);

// The largest |dθ_k/dθ1| over input angles θ1 ∈ [theta_a, theta_b] (radians, absolute) of joint k:
// 1 for joints 0 and 2, and for joints 1 and 3 the bound of eq. (2.4)'s θ2(θ1),
// |dθ2/dθ1| = |S D| / (S² cos²(θ1/2) + D² sin²(θ1/2)), S = sin((β+α)/2), D = sin((β−α)/2).
double joint_rate_bound(const BennettLinkage& linkage, int joint, double theta_a, double theta_b);

}  // namespace screwmesh::geom
