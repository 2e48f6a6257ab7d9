// Throughput of the finite screw cylindroid's generator evaluator (Ramahi-Tokad eq. 38), one core.
#include <benchmark/benchmark.h>

#include <vector>

#include "random_geometry.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"

namespace {

using namespace screwmesh::geom;

FiniteScrewCylindroid sample_cylindroid() {
  screwmesh::test::RandomGeometry rnd(3);
  return FiniteScrewCylindroid(rnd.unit(), rnd.vec(10), rnd.unit(), rnd.vec(10));
}

std::vector<double> sample_alphas(std::size_t n) {
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = -M_PI + 2 * M_PI * (i + 0.5) / n;
  return a;
}

// A world Line (direction + moment) per α: what a mesher asks for.
void BM_CylindroidGenerator(benchmark::State& state) {
  const FiniteScrewCylindroid f = sample_cylindroid();
  const auto alphas = sample_alphas(4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.generator(alphas[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CylindroidGenerator);

// The same lines on a uniform grid, sample_generators (what a mesher does), per line.
void BM_CylindroidSampleGenerators(benchmark::State& state) {
  const FiniteScrewCylindroid f = sample_cylindroid();
  std::vector<Line> lines(4096);
  for (auto _ : state) {
    f.sample_generators(-M_PI, 2 * M_PI / 4096, lines);
    benchmark::DoNotOptimize(lines.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 4096);
}
BENCHMARK(BM_CylindroidSampleGenerators);

// The full finite screw (θ, n, λ, ζ⊥) of a generator, closed form (eq. 19).
void BM_CylindroidScrewClosedForm(benchmark::State& state) {
  const FiniteScrewCylindroid f = sample_cylindroid();
  const auto alphas = sample_alphas(4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.screw(alphas[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CylindroidScrewClosedForm);

// The same screw by the general route (eqs. 13-16), for comparison.
void BM_CylindroidScrewGeneralRoute(benchmark::State& state) {
  const FiniteScrewCylindroid f = sample_cylindroid();
  const auto alphas = sample_alphas(4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.screw_general(alphas[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CylindroidScrewGeneralRoute);

void BM_CylindroidConstruct(benchmark::State& state) {
  screwmesh::test::RandomGeometry rnd(4);
  std::vector<Vec3> v;
  for (int i = 0; i < 4096; ++i) v.push_back(rnd.unit());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(FiniteScrewCylindroid(v[i & 4095], v[(i + 1) & 4095], v[(i + 2) & 4095], v[(i + 3) & 4095]));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CylindroidConstruct);

}  // namespace
