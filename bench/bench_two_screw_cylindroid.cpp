// Throughput of the cylindroid of two screws: construction (principal frame included) and
// generator evaluation, one core.
#include <benchmark/benchmark.h>

#include <vector>

#include "random_geometry.h"
#include "screwmesh/geom/two_screw_cylindroid.h"

namespace {

using namespace screwmesh::geom;

std::vector<Screw> sample_screws(std::size_t n) {
  screwmesh::test::RandomGeometry rnd(3);
  std::vector<Screw> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back({rnd.line(5), rnd.uniform(-2, 2)});
  return v;
}

void BM_TwoScrewCylindroidFromScrews(benchmark::State& state) {
  const auto s = sample_screws(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(TwoScrewCylindroid::from_screws(s[i & 4095], s[(i + 1) & 4095]));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TwoScrewCylindroidFromScrews);

void BM_TwoScrewCylindroidGenerator(benchmark::State& state) {
  const auto s = sample_screws(2);
  const auto c = TwoScrewCylindroid::from_screws(s[0], s[1]);
  double theta = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.generator(theta));
    theta += 1e-3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TwoScrewCylindroidGenerator);

}  // namespace
