// render: tiles in parallel, camera samples through the integrator, lines, film to 8 bits —
// in ray packets of the width the device traces natively.
#include "screwmesh/raytrace/render.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>

#include "edges.h"
#include "film.h"
#include "integrator.h"
#include "ray_log.h"
#include "screwmesh/core/error.h"

namespace screwmesh::raytrace {

namespace {

void validate(const RenderOptions& o) {
  const auto need = [](bool ok, const char* field, const std::string& what) {
    if (!ok) throw core::InputError(field, what);
  };
  need(o.width >= 1 && o.width <= 32768, "width", "must be in [1, 32768] pixels");
  need(o.height >= 1 && o.height <= 32768, "height", "must be in [1, 32768] pixels");
  need(o.samples_per_pixel >= 1 && o.samples_per_pixel <= 4096, "samples", "must be in [1, 4096]");
  need(o.ao_samples >= 0 && o.ao_samples <= 256, "ao_samples", "must be in [0, 256]");
  need(o.shadow_samples >= 1 && o.shadow_samples <= 256, "shadow_samples", "must be in [1, 256]");
  need(o.threads >= 0, "threads", "must be >= 0");
  need(std::isfinite(o.ao_radius) && o.ao_radius > 0, "ao_radius", "must be > 0");
  need(std::isfinite(o.light_radius_deg) && o.light_radius_deg >= 0 && o.light_radius_deg < 80,
       "light_radius_deg", "must be in [0, 80)");
  need(o.light_direction.allFinite() && o.light_direction.norm() > 0, "light_direction",
       "must be a non-zero vector");
}

// A camera packet is a block of pixels: 4 × 4 for 16 lanes, 4 × 2 for 8, 2 × 2 for 4.
template <int W>
struct PixelBlock {
  static constexpr int width = W == 4 ? 2 : 4;
  static constexpr int height = W / width;
  static int x(int lane) { return lane % width; }
  static int y(int lane) { return lane / width; }
};

// What every tile of one render shares.
struct RenderJob {
  const Scene::Impl& scene;
  const Camera& camera;
  const RenderOptions& options;
  const Integrator integrator;
  const EdgeDetector edges;
  const std::array<float, 3> line;
  std::atomic<std::uint64_t> camera_rays{0}, shadow_rays{0}, occlusion_rays{0};

  RenderJob(const Scene::Impl& s, const Camera& c, const RenderOptions& o)
      : scene(s), camera(c), options(o), integrator(s, c, o), edges(s, c, o),
        line{float(o.line_color.x()), float(o.line_color.y()), float(o.line_color.z())} {}
};

// Lane i: a camera ray through sample `index` of its pixel; lanes off the image are inactive.
template <int W>
void fill_camera_packet(IntersectPacket<W>& p, const Camera& camera, const SampleLanes<W>& film,
                        std::uint32_t index, int bx, int by, int width, int height) {
  const float sx = 2.0f / float(width), sy = 2.0f / float(height);
  float u[W], v[W];
  film.get(index, u, v);
#pragma GCC ivdep
  for (int i = 0; i < W; ++i) {
    const int x = bx + PixelBlock<W>::x(i), y = by + PixelBlock<W>::y(i);
    const CameraRay r = camera.ray((float(x) + u[i]) * sx - 1.0f, 1.0f - (float(y) + v[i]) * sy);
    set_lane<W>(p, i, (x < width) & (y < height), r.ox, r.oy, r.oz, r.dx, r.dy, r.dz);
  }
}

// Every sample of the pixel block at (bx, by), shaded into the film.
template <int W>
void trace_block(const RenderJob& job, Tracer<W>& tracer, int bx, int by, TileFilm& film) {
  const RenderOptions& o = job.options;
  PixelSampler pixels[W];
  for (int i = 0; i < W; ++i)
    pixels[i] = PixelSampler(o.seed, bx + PixelBlock<W>::x(i), by + PixelBlock<W>::y(i));
  const BlockSamplers<W> samplers(pixels, Integrator::kFilmDimension, Integrator::kLightDimension,
                                  Integrator::kOcclusionDimension);
  // Sample k + 1 is traced before sample k is shaded (trace_ahead).
  trace_ahead<W>(
      tracer, job.scene, o.samples_per_pixel,
      [&](int k, IntersectPacket<W>& p) {
        fill_camera_packet<W>(p, job.camera, samplers.film, std::uint32_t(k), bx, by, o.width, o.height);
      },
      [&](int k, const IntersectPacket<W>& p) {
        float rgba[W][4];
        job.integrator.shade<W>(tracer, p, samplers, std::uint32_t(k), rgba);
        for (int i = 0; i < W; ++i)
          if (p.valid[i]) film.add(bx + PixelBlock<W>::x(i), by + PixelBlock<W>::y(i), rgba[i]);
      });
}

// The tile [x0, x1) × [y0, y1) of the image: its pixel blocks traced and shaded, its lines
// found, resolved into the image; its rays added to the job's counts (and to the ray log).
template <int W>
void render_tile(RenderJob& job, int x0, int y0, int x1, int y1, Image& image) {
  DenormalsOff ftz;
  TileRays<W> log;
  RayLog* ray_log = job.options.ray_log;
  Tracer<W> tracer(job.scene.scene, ray_log ? &log : nullptr);
  TileFilm film(x0, y0, x1, y1);
  for (int by = y0; by < y1; by += PixelBlock<W>::height)
    for (int bx = x0; bx < x1; bx += PixelBlock<W>::width) trace_block<W>(job, tracer, bx, by, film);
  float coverage[TileFilm::kSize * TileFilm::kSize] = {};
  if (job.edges.enabled()) job.edges.tile<W>(tracer, x0, y0, x1, y1, coverage);
  film.resolve(coverage, job.options.samples_per_pixel, job.line.data(), image);
  job.camera_rays += tracer.counts.camera;
  job.shadow_rays += tracer.counts.shadow;
  job.occlusion_rays += tracer.counts.occlusion;
  if (ray_log) {
    std::lock_guard lock(ray_log->mutex);
    ray_log->tiles<W>().push_back(std::move(log));
  }
}

// Every tile of the image, in parallel on the options' threads, each one reported done to
// options.progress.
template <int W>
void render_tiles(RenderJob& job, Image& image) {
  const int width = job.options.width, height = job.options.height, t = TileFilm::kSize;
  const int tiles_x = (width + t - 1) / t, tiles = tiles_x * ((height + t - 1) / t);
  std::atomic<int> tiles_done{0};
  const auto render_range = [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k < r.end(); ++k) {
      const int x0 = (k % tiles_x) * t, y0 = (k / tiles_x) * t;
      render_tile<W>(job, x0, y0, std::min(x0 + t, width), std::min(y0 + t, height), image);
      const int done = ++tiles_done;
      if (job.options.progress) job.options.progress(double(done) / tiles);
    }
  };
  tbb::task_arena arena(job.options.threads > 0 ? job.options.threads : tbb::task_arena::automatic);
  arena.execute([&] { tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), render_range); });
}

}  // namespace

Image render(const Scene& scene, const Camera& camera, const RenderOptions& options,
             RenderStats* stats) {
  validate(options);
  const auto start = std::chrono::steady_clock::now();
  RenderJob job(scene.impl(), camera, options);
  Image image(options.width, options.height, options.background == Background::transparent);
  switch (scene.impl().packet_width()) {
    case 16: render_tiles<16>(job, image); break;
    case 8: render_tiles<8>(job, image); break;
    default: render_tiles<4>(job, image); break;
  }
  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->camera_rays = job.camera_rays;
    stats->shadow_rays = job.shadow_rays;
    stats->occlusion_rays = job.occlusion_rays;
    stats->packet_width = scene.impl().packet_width();
  }
  return image;
}

}  // namespace screwmesh::raytrace
