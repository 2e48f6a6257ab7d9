// Throughput of Chasles' decomposition and its inverse, one core.
#include <benchmark/benchmark.h>

#include <vector>

#include "random_geometry.h"
#include "screwmesh/geom/finite_screw.h"

namespace {

using namespace screwmesh::geom;

std::vector<RigidTransform> sample_transforms(std::size_t n) {
  screwmesh::test::RandomGeometry rnd(1);
  std::vector<RigidTransform> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(rnd.transform(10));
  return v;
}

void BM_TransformToScrew(benchmark::State& state) {
  const auto ts = sample_transforms(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(FiniteScrew::from_transform(ts[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TransformToScrew);

void BM_ScrewToTransform(benchmark::State& state) {
  std::vector<FiniteScrew> ss;
  for (const auto& t : sample_transforms(4096)) ss.push_back(FiniteScrew::from_transform(t));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ss[i++ & 4095].to_transform());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScrewToTransform);

}  // namespace
