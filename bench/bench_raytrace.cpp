// The renderer, once per instruction set this CPU has (sse4.2: 4-wide packets, avx and avx2: 8,
// avx512: 16): rays per second on 2 threads, a 1920×1080 figure (4 samples a pixel, shadows,
// ambient occlusion, lines), and the ratio of a whole render's time to the time Embree's
// traversal alone takes on the same rays (the same rtcIntersect/rtcOccluded calls of the
// device's width, replayed from a log without shading).
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "ray_log.h"
#include "screwmesh/raytrace/device.h"
#include "screwmesh/raytrace/figure.h"
#include "simple_meshes.h"
#include "screwmesh/geom/vec.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::raytrace;
using geom::Vec3;

// CPU seconds of the process so far (all threads): on a loaded machine, CPU time / threads is
// what the wall time of a render would be on a quiet one.
double cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// A ruled surface like a cylindroid (z = b sin 2θ on the generators through the z axis).
core::TriangleMesh ruled_surface(double r, double b, int nr, int nt) {
  return test::grid_mesh(nt, nr, [&](int j, int i) {
    const double th = M_PI * j / nt, s = -r + 2 * r * i / nr;
    return Vec3(s * std::cos(th), s * std::sin(th), b * std::sin(2 * th));
  });
}

// About 230k triangles and a few tubes: a cylindroid figure with solids beside it.
Figure bench_figure(int width, int height) {
  Figure f;
  f.parts.push_back({"cylindroid", ruled_surface(2, 1, 200, 400), Vec3(0.85, 0.55, 0.2)});
  f.parts.push_back({"sphere", test::sphere_mesh(Vec3(-3, 0, 0), 0.8, 120, 240), Vec3(0.6, 0.6, 0.6)});
  f.parts.push_back({"box", test::box_mesh(Vec3(2.5, -1, -1), Vec3(3.5, 1, 0.5)), Vec3(0.3, 0.5, 0.8)});
  f.lines.push_back({{Vec3(0, 0, -1.6), Vec3(0, 0, 1.6)}, Vec3(0.1, 0.1, 0.1), 0, {}});
  f.lines.push_back({{Vec3(-2.5, 0, 0), Vec3(2.5, 0, 0)}, Vec3(0.8, 0.1, 0.1), 0, {}});
  f.lines.push_back({{Vec3(0, -2.5, 0), Vec3(0, 2.5, 0)}, Vec3(0.1, 0.6, 0.1), 0, {}});
  f.options.width = width;
  f.options.height = height;
  f.options.samples_per_pixel = 4;
  f.options.threads = 2;
  return f;
}

const char* const kIsas[] = {"sse4.2", "avx", "avx2", "avx512"};

// The device of the benchmark's ISA argument, or none (the run is skipped) where the CPU lacks it.
std::optional<Device> isa_device(benchmark::State& state) {
  const char* isa = kIsas[state.range(2)];
  state.SetLabel(isa);
  if (!cpu_has_isa(isa)) {
    state.SkipWithError((std::string("this CPU has no ") + isa).c_str());
    return std::nullopt;
  }
  return Device(std::string("isa=") + isa);
}

void isa_args(benchmark::internal::Benchmark* b, int width, int height) {
  for (int isa = 0; isa < 4; ++isa) b->Args({width, height, isa});
}

void BM_RenderFigure(benchmark::State& state) {
  const auto device = isa_device(state);
  if (!device) return;
  const Figure f = bench_figure(int(state.range(0)), int(state.range(1)));
  const Scene scene(f.parts, f.lines, 35.0, *device);
  const Camera camera = frame_figure(f);
  RenderStats stats;
  double seconds = 0, rays = 0, cpu = 0;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    benchmark::DoNotOptimize(render(scene, camera, f.options, &stats));
    cpu += cpu_seconds() - c0;
    state.SetIterationTime(stats.seconds);
    seconds += stats.seconds;
    rays += double(stats.rays());
  }
  state.counters["Mrays/s"] = rays / seconds / 1e6;
  state.counters["cpu_s/frame"] = cpu / double(state.iterations());
  state.counters["rays/px"] = double(stats.rays()) / (f.options.width * f.options.height);
}
BENCHMARK(BM_RenderFigure)->Apply([](auto* b) { isa_args(b, 1920, 1080); })->UseManualTime()->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Whole render ÷ traversal alone on the rays that render traced.
void BM_RenderOverTraversal(benchmark::State& state) {
  const auto device = isa_device(state);
  if (!device) return;
  const Figure f = bench_figure(int(state.range(0)), int(state.range(1)));
  const Scene scene(f.parts, f.lines, 35.0, *device);
  const Camera camera = frame_figure(f);
  RayLog log;
  RenderOptions logged = f.options;
  logged.ray_log = &log;
  render(scene, camera, logged);
  // The least time of each over the iterations, render and replay alternating: a shared
  // machine only ever adds time, so the minima are the least disturbed measures of both.
  double render_s = 1e30, traverse_s = 1e30;
  RenderStats stats;
  for (auto _ : state) {
    benchmark::DoNotOptimize(render(scene, camera, f.options, &stats));
    render_s = std::min(render_s, stats.seconds);
    traverse_s = std::min(traverse_s, replay(scene, log, f.options.threads));
    state.SetIterationTime(stats.seconds);
  }
  state.counters["ratio"] = render_s / traverse_s;
  state.counters["traversal Mrays/s"] = double(log.rays()) / traverse_s / 1e6;
  state.counters["render Mrays/s"] = double(stats.rays()) / render_s / 1e6;
}
BENCHMARK(BM_RenderOverTraversal)->Apply([](auto* b) { isa_args(b, 960, 540); })->UseManualTime()->Unit(benchmark::kMillisecond)
    ->Iterations(7);

}  // namespace
