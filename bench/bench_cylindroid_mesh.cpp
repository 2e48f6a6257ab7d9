// Cylindroid tessellation: display surface throughput and printable solid time.
#include <benchmark/benchmark.h>

#include <numbers>

#include "screwmesh/mesh/cylindroid_surface.h"
#include "screwmesh/mesh/ruled_surface_mesh.h"
#include "screwmesh/mesh/conoid_solid.h"

namespace {

using namespace screwmesh;
constexpr double pi = std::numbers::pi;
// Ramahi-Tokad Example 1 at model scale 10 (mm): A = 10 (Y2 − Y1)/2, t ∈ [−60, 60], whole surface.
const double example1_A = 10.0 * 0.5 * (1.303544258403959 + 3.324270200567649);

// Display surface, sampling included; arg = chordal error in µm.
void BM_CylindroidDisplaySurface(benchmark::State& state) {
  const mesh::RuledSurface s = mesh::cylindroid_surface({}, example1_A, -pi / 2, pi / 2, -60.0, 60.0);
  const double eps = static_cast<double>(state.range(0)) * 1e-3;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const core::TriangleMesh m = mesh::ruled_surface_mesh(s, eps);
    triangles += m.triangle_count();
    benchmark::DoNotOptimize(m.vertices.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(triangles));
  state.counters["triangles"] = static_cast<double>(triangles) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CylindroidDisplaySurface)->Arg(50)->Arg(5)->Arg(1)->Unit(benchmark::kMillisecond);

// Printable solid (hub ∪ slab by corefinement) at the default chordal error (0.05 mm);
// arg = thickness in 0.1 mm. The same surface as the display bench: 120 mm across.
void BM_CylindroidSolid(benchmark::State& state) {
  const mesh::RuledSurface s = mesh::cylindroid_surface({}, example1_A, -pi / 2, pi / 2, -60.0, 60.0);
  mesh::SolidOptions o;
  o.thickness = static_cast<double>(state.range(0)) * 0.1;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const core::TriangleMesh m = mesh::conoid_solid(s, mesh::cylindroid_nodal_line({}), o);
    triangles = m.triangle_count();
    benchmark::DoNotOptimize(m.vertices.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_CylindroidSolid)->Arg(20)->Arg(10)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
