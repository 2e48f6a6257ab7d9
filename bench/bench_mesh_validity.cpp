// Mesh validity throughput on a ~200k-triangle torus, and the cost of building Bennett link parts.
#include <benchmark/benchmark.h>

#include "mesh_fixtures.h"
#include "screwmesh/mesh/mesh_validity.h"

namespace {

using namespace screwmesh;

void BM_CheckMeshTorus(benchmark::State& state) {
  const int nu = static_cast<int>(state.range(0)), nv = nu / 2;
  const core::TriangleMesh torus = test::torus_mesh(40, 12, nu, nv);
  for (auto _ : state) {
    const mesh::MeshValidity v = mesh::check_mesh(torus);
    if (!v.valid) state.SkipWithError("torus not valid");
    benchmark::DoNotOptimize(v.volume);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(torus.triangle_count()));
  state.counters["triangles"] = static_cast<double>(torus.triangle_count());
}
BENCHMARK(BM_CheckMeshTorus)->Arg(64)->Arg(448)->Unit(benchmark::kMillisecond);  // 4k, 200k triangles

}  // namespace

#include "bennett_fixture.h"
#include "screwmesh/mesh/bennett_link_parts.h"

namespace {

// The four link parts of a Bennett linkage (a = 60, α = 50°, b = 40) at the default resolution
// (chordal error 0.05 mm, longest link 80 mm): three solids fused per link.
void BM_BennettLinkParts(benchmark::State& state) {
  const auto linkage = screwmesh::test::DhBennett::from(60, 50 * M_PI / 180, 40);
  const auto axes = linkage.axes(1.1);
  for (auto _ : state) {
    const auto parts = screwmesh::mesh::bennett_link_parts(axes);
    benchmark::DoNotOptimize(parts.links[0].triangles.data());
  }
}
BENCHMARK(BM_BennettLinkParts)->Unit(benchmark::kMillisecond);

}  // namespace
