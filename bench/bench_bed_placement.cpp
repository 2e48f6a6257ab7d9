// The print stage's geometry: laying a part flat (its planar faces, no hull) and choosing the
// print's orientation (convex hull planes, overhang area per candidate), on a torus of 4k and
// 200k triangles, and the clearance coupon.
#include <benchmark/benchmark.h>

#include "mesh_fixtures.h"
#include "screwmesh/mesh/bed_placement.h"
#include "screwmesh/mesh/clearance_coupon.h"
#include "screwmesh/mesh/print_orientation.h"

namespace {

using namespace screwmesh;

void BM_LayFlatTorus(benchmark::State& state) {
  const int nu = static_cast<int>(state.range(0));
  const core::TriangleMesh torus = test::torus_mesh(40, 12, nu, nu / 2);
  for (auto _ : state) benchmark::DoNotOptimize(mesh::lay_flat(torus).translation.data());
  state.counters["triangles"] = static_cast<double>(torus.triangle_count());
}
BENCHMARK(BM_LayFlatTorus)->Arg(64)->Arg(448)->Unit(benchmark::kMillisecond);

void BM_PrintOrientationTorus(benchmark::State& state) {
  const int nu = static_cast<int>(state.range(0));
  const core::TriangleMesh torus = test::torus_mesh(40, 12, nu, nu / 2);
  for (auto _ : state) benchmark::DoNotOptimize(mesh::print_orientation(torus).overhang_area);
  state.counters["triangles"] = static_cast<double>(torus.triangle_count());
}
BENCHMARK(BM_PrintOrientationTorus)->Arg(64)->Arg(448)->Unit(benchmark::kMillisecond);

void BM_ClearanceCoupon(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(mesh::clearance_coupon().mesh.triangles.data());
}
BENCHMARK(BM_ClearanceCoupon)->Unit(benchmark::kMillisecond);

}  // namespace
