// render: tiles in parallel, camera samples through the integrator, lines, film to 8 bits.
#include "screwmesh/raytrace/render.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "edges.h"
#include "integrator.h"
#include "ray_log.h"
#include "screwmesh/geom/input_error.h"
#include "screwmesh/raytrace/progress_bar.h"

namespace screwmesh::raytrace {

namespace {

constexpr int kTile = 16;   // pixels a side
constexpr int kBlock = 4;   // a camera packet is a 4 × 4 block of pixels

void validate(const RenderOptions& o) {
  const auto need = [](bool ok, const char* field, const std::string& what) {
    if (!ok) throw geom::InputError(field, what);
  };
  need(o.width >= 1 && o.width <= 32768, "width", "must be in [1, 32768] pixels");
  need(o.height >= 1 && o.height <= 32768, "height", "must be in [1, 32768] pixels");
  need(o.samples_per_pixel >= 1 && o.samples_per_pixel <= 4096, "samples", "must be in [1, 4096]");
  need(o.ao_samples >= 0 && o.ao_samples <= 256, "ao_samples", "must be in [0, 256]");
  need(o.threads >= 0, "threads", "must be >= 0");
  need(std::isfinite(o.ao_radius) && o.ao_radius > 0, "ao_radius", "must be > 0");
  need(std::isfinite(o.light_radius_deg) && o.light_radius_deg >= 0 && o.light_radius_deg < 80,
       "light_radius_deg", "must be in [0, 80)");
  need(o.light_direction.allFinite() && o.light_direction.norm() > 0, "light_direction",
       "must be a non-zero vector");
}

// Linear [0, 1] to 8-bit sRGB through a table (IEC 61966-2-1).
struct SrgbTable {
  static constexpr int kSize = 4096;
  std::array<std::uint8_t, kSize + 1> value;
  SrgbTable() {
    for (int i = 0; i <= kSize; ++i) {
      const double x = double(i) / kSize;
      const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
      value[std::size_t(i)] = std::uint8_t(std::lround(255.0 * s));
    }
  }
  std::uint8_t operator()(float x) const {
    return value[std::size_t(std::clamp(x, 0.0f, 1.0f) * kSize + 0.5f)];
  }
};

void fill_camera_packet(IntersectPacket& p, const Camera& camera, const PixelSampler* samplers,
                        std::uint32_t index, int bx, int by, int width, int height) {
  RTCRayHit16& rh = p.rayhit;
  const float sx = 2.0f / float(width), sy = 2.0f / float(height);
  for (int i = 0; i < kLanes; ++i) {
    const int x = bx + i % kBlock, y = by + i / kBlock;
    p.valid[i] = x < width && y < height ? -1 : 0;
    const Sample2 s = samplers[i].get(index, Integrator::kFilmDimension);
    const CameraRay r = camera.ray((float(x) + s.u) * sx - 1.0f, 1.0f - (float(y) + s.v) * sy);
    set_lane(rh, i, r.ox, r.oy, r.oz, r.dx, r.dy, r.dz);
  }
}

}  // namespace

Image render(const Scene& scene, const Camera& camera, const RenderOptions& options,
             RenderStats* stats) {
  validate(options);
  const auto start = std::chrono::steady_clock::now();
  const Scene::Impl& s = scene.impl();
  const int width = options.width, height = options.height;
  const Integrator integrator(s, camera, options);
  const EdgeDetector edges(s, camera, options);
  static const SrgbTable srgb;
  const float line[3] = {float(options.line_color.x()), float(options.line_color.y()),
                         float(options.line_color.z())};
  const bool transparent = options.background == Background::transparent;
  const int spp = options.samples_per_pixel;

  Image image(width, height, transparent);
  const int tiles_x = (width + kTile - 1) / kTile, tiles_y = (height + kTile - 1) / kTile;
  const int tiles = tiles_x * tiles_y;
  std::atomic<int> tiles_done{0};
  ProgressBar progress("rendering", options.progress, [&] { return Progress{double(tiles_done) / tiles, ""}; });
  std::atomic<std::uint64_t> camera_rays{0}, shadow_rays{0}, occlusion_rays{0};

  const auto render_tile = [&](int tile) {
    DenormalsOff ftz;
    const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
    const int x1 = std::min(x0 + kTile, width), y1 = std::min(y0 + kTile, height);
    TileRays log;
    Tracer tracer(s.scene, options.ray_log ? &log : nullptr);
    float film[kTile * kTile][4] = {};
    for (int by = y0; by < y1; by += kBlock)
      for (int bx = x0; bx < x1; bx += kBlock) {
        PixelSampler samplers[kLanes];
        for (int i = 0; i < kLanes; ++i)
          samplers[i] = PixelSampler(options.seed, bx + i % kBlock, by + i / kBlock);
        for (int k = 0; k < spp; ++k) {
          IntersectPacket p;
          fill_camera_packet(p, camera, samplers, std::uint32_t(k), bx, by, width, height);
          tracer.intersect(p, true, tracer.counts.camera);
          float rgba[kLanes][4];
          integrator.shade(tracer, p, samplers, std::uint32_t(k), rgba);
          for (int i = 0; i < kLanes; ++i) {
            if (!p.valid[i]) continue;
            float* f = film[(by - y0 + i / kBlock) * kTile + (bx - x0 + i % kBlock)];
            for (int c = 0; c < 4; ++c) f[c] += rgba[i][c];
          }
        }
      }
    float coverage[kTile * kTile] = {};
    if (edges.enabled()) edges.tile(tracer, x0, y0, x1, y1, coverage);
    const float inv = 1.0f / float(spp);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const float* f = film[(y - y0) * kTile + (x - x0)];
        const float e = coverage[(y - y0) * (x1 - x0) + (x - x0)];
        // The line over the shaded picture, premultiplied; then back to straight alpha.
        const float a = f[3] * inv * (1 - e) + e;
        std::uint8_t* out = &image.rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
        for (int c = 0; c < 3; ++c) {
          const float premultiplied = f[c] * inv * (1 - e) + line[c] * e;
          out[c] = srgb(a > 0 ? premultiplied / a : 0.0f);
        }
        out[3] = std::uint8_t(std::lround(255.0f * std::clamp(a, 0.0f, 1.0f)));
      }
    camera_rays += tracer.counts.camera;
    shadow_rays += tracer.counts.shadow;
    occlusion_rays += tracer.counts.occlusion;
    if (options.ray_log) {
      std::lock_guard lock(options.ray_log->mutex);
      options.ray_log->tiles.push_back(std::move(log));
    }
    ++tiles_done;
    progress.tick();
  };

  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int t = r.begin(); t < r.end(); ++t) render_tile(t);
                      });
  });
  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->camera_rays = camera_rays;
    stats->shadow_rays = shadow_rays;
    stats->occlusion_rays = occlusion_rays;
  }
  return image;
}

}  // namespace screwmesh::raytrace
