// Replay of a render's logged rays: the same Embree calls, no shading.
#include "ray_log.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>

#include "scene_data.h"

namespace screwmesh::raytrace {

std::size_t RayLog::rays() const {
  std::size_t n = 0;
  for (const TileRays& t : tiles) {
    for (const auto& p : t.intersect)
      for (int v : p.valid) n += v != 0;
    for (const auto& p : t.occluded)
      for (int v : p.valid) n += v != 0;
  }
  return n;
}

double replay(const Scene& scene, const RayLog& log, int threads) {
  const RTCScene handle = scene.impl().scene;
  const auto start = std::chrono::steady_clock::now();
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, log.tiles.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
      DenormalsOff ftz;
      for (std::size_t t = r.begin(); t < r.end(); ++t) {
        const TileRays& tile = log.tiles[t];
        for (std::size_t i = 0; i < tile.intersect.size(); ++i) {
          IntersectPacket p = tile.intersect[i];
          RTCIntersectContext ctx;
          rtcInitIntersectContext(&ctx);
          if (tile.coherent[i]) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
          rtcIntersect16(p.valid, handle, &ctx, &p.rayhit);
        }
        for (const OccludedPacket& q : tile.occluded) {
          OccludedPacket p = q;
          RTCIntersectContext ctx;
          rtcInitIntersectContext(&ctx);
          rtcOccluded16(p.valid, handle, &ctx, &p.ray);
        }
      }
    });
  });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace screwmesh::raytrace
