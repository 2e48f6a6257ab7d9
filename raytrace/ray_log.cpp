// Replay of a render's logged rays: the same Embree calls, no shading.
#include "ray_log.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>

#include "scene_data.h"

namespace screwmesh::raytrace {

namespace {

template <int W>
std::size_t count_rays(const std::vector<TileRays<W>>& tiles) {
  std::size_t n = 0;
  for (const TileRays<W>& t : tiles) {
    for (const auto& p : t.intersect)
      for (int v : p.valid) n += v != 0;
    for (const auto& p : t.occluded)
      for (int v : p.valid) n += v != 0;
  }
  return n;
}

template <int W>
void replay_tile(RTCScene handle, const TileRays<W>& tile) {
  for (std::size_t i = 0; i < tile.intersect.size(); ++i) {
    IntersectPacket<W> p = tile.intersect[i];
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (tile.coherent[i]) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    embree_intersect<W>(p.valid, handle, &ctx, &p.rayhit);
  }
  for (const OccludedPacket<W>& q : tile.occluded) {
    OccludedPacket<W> p = q;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    embree_occluded<W>(p.valid, handle, &ctx, &p.ray);
  }
}

template <int W>
void replay_tiles(RTCScene handle, const std::vector<TileRays<W>>& tiles) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      DenormalsOff ftz;
                      for (std::size_t t = r.begin(); t < r.end(); ++t) replay_tile<W>(handle, tiles[t]);
                    });
}

}  // namespace

std::size_t RayLog::rays() const {
  return count_rays(tiles4) + count_rays(tiles8) + count_rays(tiles16);
}

double replay(const Scene& scene, const RayLog& log, int threads) {
  const RTCScene handle = scene.impl().scene;
  const auto start = std::chrono::steady_clock::now();
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    replay_tiles<4>(handle, log.tiles4);
    replay_tiles<8>(handle, log.tiles8);
    replay_tiles<16>(handle, log.tiles16);
  });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace screwmesh::raytrace
