#include "screwmesh/mesh/link_collisions.h"

#include <cmath>

#include <tbb/parallel_for.h>

#include "cgal_queries.h"
#include "screwmesh/core/error.h"

namespace screwmesh::mesh {

std::vector<std::array<int, 2>> colliding_links(const std::array<core::TriangleMesh, 4>& links) {
  return detail::intersecting_pairs({links.begin(), links.end()});
}

ThetaSweep collision_free_theta(const BennettLinkParts& parts, const JointAxesAt& axes_at, int samples,
                                double begin, double end) {
  if (samples < 2) throw core::InputError("samples", "must be at least 2");
  if (!(end > begin)) throw core::InputError("end", "must be greater than begin");
  ThetaSweep sweep;
  const bool full = std::abs(end - begin - 2 * M_PI) < 1e-12;
  const int n = samples;  // on a full turn the sample at `end` would repeat the one at `begin`
  const double step = full ? (end - begin) / n : (end - begin) / (n - 1);
  for (int k = 0; k < n; ++k) sweep.theta.push_back(begin + k * step);
  // The samples are independent: in parallel, each into its own slot (axes_at must allow that).
  sweep.collision_free.assign(std::size_t(n), 0);
  tbb::parallel_for(0, n, [&](int k) {
    const auto at = std::size_t(k);
    sweep.collision_free[at] = colliding_links(posed_links(parts, axes_at(sweep.theta[at]))).empty();
  });
  // Maximal runs of free samples.
  std::vector<std::array<int, 2>> runs;
  for (int k = 0; k < n;) {
    if (!sweep.collision_free[k]) { ++k; continue; }
    int l = k;
    while (l + 1 < n && sweep.collision_free[l + 1]) ++l;
    runs.push_back({k, l});
    k = l + 1;
  }
  sweep.full_turn = full && runs.size() == 1 && runs[0][0] == 0 && runs[0][1] == n - 1;
  if (sweep.full_turn) {
    sweep.free_ranges.push_back({begin, end});
    return sweep;
  }
  const bool wraps = full && runs.size() > 1 && runs.front()[0] == 0 && runs.back()[1] == n - 1;
  for (std::size_t r = wraps ? 1 : 0; r < runs.size(); ++r) {
    const bool last_wrapping = wraps && r + 1 == runs.size();
    const double hi = last_wrapping ? sweep.theta[runs.front()[1]] + 2 * M_PI : sweep.theta[runs[r][1]];
    sweep.free_ranges.push_back({sweep.theta[runs[r][0]], hi});
  }
  return sweep;
}

}  // namespace screwmesh::mesh
