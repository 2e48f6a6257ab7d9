// Three-position RR syntheses per second on one core, verification included: each iteration is a
// full synthesize_rr (closed form, Newton polish, both dyads' angles and residuals at all three
// positions, Modified Yu's coordinates, design-equation residuals, Bennett dimensions).
#include <benchmark/benchmark.h>

#include <vector>

#include "random_bennett.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/geom/three_pose_motion.h"

namespace {

using namespace screwmesh::geom;

std::vector<std::array<RigidTransform, 3>> bennett_tasks(std::size_t n) {
  screwmesh::test::RandomGeometry rnd(3);
  std::vector<std::array<RigidTransform, 3>> v;
  while (v.size() < n) {
    const auto b = screwmesh::test::TestBennett::from_tetrahedron(
        rnd.uniform(0.3, 2), -rnd.uniform(0.3, 2), rnd.uniform(0.2, 2), rnd.uniform(0.3, 2.8));
    const RigidTransform world = rnd.transform(5), body = rnd.transform(2);
    v.push_back({world * b.coupler(-1.0) * body, world * b.coupler(0.3) * body, world * b.coupler(1.7) * body});
  }
  return v;
}

void BM_SynthesizeRR(benchmark::State& state) {
  const auto tasks = bennett_tasks(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(synthesize_rr(tasks[i++ & 1023]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SynthesizeRR);

// The closed form alone (the pencil and the two dyads), for comparison.
void BM_ThreePoseMotion(benchmark::State& state) {
  const auto tasks = bennett_tasks(1024);
  std::vector<std::array<DualQuaternion, 2>> q;
  for (const auto& t : tasks)
    q.push_back({DualQuaternion::from_transform(t[1] * t[0].inverse()),
                 DualQuaternion::from_transform(t[2] * t[0].inverse())});
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& x = q[i++ & 1023];
    benchmark::DoNotOptimize(three_pose_motion(x[0], x[1]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ThreePoseMotion);

}  // namespace
