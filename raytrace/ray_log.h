#pragma once
// Internal: every ray packet of one render (RenderOptions::ray_log), and the replay of exactly
// those rtcIntersect16 / rtcOccluded16 calls without shading — the benchmark's measure of what
// traversal alone costs.
#include <mutex>
#include <vector>

#include "screwmesh/raytrace/scene.h"
#include "tracer.h"

namespace screwmesh::raytrace {

struct RayLog {
  std::mutex mutex;
  std::vector<TileRays> tiles;
  std::size_t rays() const;
};

// Traces every logged packet again on `threads` threads (0: all), tiles in parallel as the
// render did; returns the wall time in seconds.
double replay(const Scene& scene, const RayLog& log, int threads);

}  // namespace screwmesh::raytrace
