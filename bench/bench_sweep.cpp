// A sweep's throughput (issue 32, docs/sweeps.md): tasks a second on one core for each --what, over
// the seeded random tasks of `screwmesh sweep --random N --seed 1` (task i at iteration i, so
// that the mean is over as many different tasks as iterations), through pipeline::sweep_task as
// the sweep calls it, with TBB held to one thread.
#include <benchmark/benchmark.h>

#include <tbb/global_control.h>

#include "screwmesh/core/error.h"
#include "screwmesh/pipeline/sweep.h"

namespace {

using namespace screwmesh::pipeline;

void sweep_tasks(benchmark::State& state, SweepWhat what) {
  tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
  std::uint64_t index = 0, full = 0, refused = 0;
  for (auto _ : state) {
    const RandomSweepTask t = random_sweep_task(1, index++);
    try {
      const SweepOutcome o = sweep_task(t.task, {}, what);
      full += o.assembly && o.assembly->full_turn;
    } catch (const screwmesh::core::InputError&) {
      ++refused;  // a task of no linkage: a result too
    }
  }
  state.counters["tasks_per_s"] = benchmark::Counter(double(index), benchmark::Counter::kIsRate);
  state.counters["full_turn"] = double(full);
  state.counters["refused"] = double(refused);
}

void BM_SweepSynth(benchmark::State& state) { sweep_tasks(state, SweepWhat::synth); }
void BM_SweepDesign(benchmark::State& state) { sweep_tasks(state, SweepWhat::design); }
void BM_SweepPrint(benchmark::State& state) { sweep_tasks(state, SweepWhat::print); }

BENCHMARK(BM_SweepSynth)->Iterations(2000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SweepDesign)->Iterations(40)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SweepPrint)->Iterations(20)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
