#pragma once
// Internal: every ray packet of one render (RenderOptions::ray_log), and the replay of exactly
// those Embree calls without shading — the benchmark's measure of what traversal alone costs.
#include <mutex>
#include <vector>

#include "screwmesh/raytrace/scene.h"
#include "tracer.h"

namespace screwmesh::raytrace {

struct RayLog {
  std::mutex mutex;
  std::vector<TileRays<4>> tiles4;
  std::vector<TileRays<8>> tiles8;
  std::vector<TileRays<16>> tiles16;

  template <int W>
  std::vector<TileRays<W>>& tiles() {
    if constexpr (W == 4) return tiles4;
    else if constexpr (W == 8) return tiles8;
    else return tiles16;
  }
  template <int W>
  const std::vector<TileRays<W>>& tiles() const {
    return const_cast<RayLog*>(this)->tiles<W>();
  }
  std::size_t rays() const;
};

// Traces every logged packet again on `threads` threads (0: all), tiles in parallel as the
// render did; returns the wall time in seconds.
double replay(const Scene& scene, const RayLog& log, int threads);

}  // namespace screwmesh::raytrace
