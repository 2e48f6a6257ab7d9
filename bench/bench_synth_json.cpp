// The synth subcommand's computation in C++, JSON in and JSON out (spec::compute_synth, what the
// Python module's synthesize calls), against synthesize_rr alone: the baseline of the module's
// call cost (docs/python.md, "Cost of a call"). Tsai and Roth's task, in both input forms.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "screwmesh/spec/synthesis_json.h"

namespace {

using screwmesh::spec::json;

json tsai_roth() {
  std::ifstream in(std::string(SCREWMESH_SOURCE_DIR) + "/samples/tsai_roth.json");
  std::stringstream s;
  s << in.rdbuf();
  json j = json::parse(s.str());
  j.erase("description");
  return j;
}

// The same task as three positions: the identity, then S12 and S13 as transforms.
json tsai_roth_positions() {
  const json screws = tsai_roth()["relative_screws"];
  json positions = json::array({screwmesh::spec::to_json(screwmesh::geom::RigidTransform::identity())});
  for (int k = 0; k < 2; ++k)
    positions.push_back(screwmesh::spec::to_json(screwmesh::spec::read_displacement(screws[k], "s").to_transform()));
  return {{"positions", positions}};
}

void BM_ComputeSynthRelativeScrews(benchmark::State& state) {
  const json in = tsai_roth();
  for (auto _ : state) benchmark::DoNotOptimize(screwmesh::spec::compute_synth(in));
}
BENCHMARK(BM_ComputeSynthRelativeScrews);

void BM_ComputeSynthPositions(benchmark::State& state) {
  const json in = tsai_roth_positions();
  for (auto _ : state) benchmark::DoNotOptimize(screwmesh::spec::compute_synth(in));
}
BENCHMARK(BM_ComputeSynthPositions);

// synthesize_rr alone on the same task (no JSON either way).
void BM_SynthesizeRRTsaiRoth(benchmark::State& state) {
  const json screws = tsai_roth()["relative_screws"];
  const auto s12 = screwmesh::spec::read_displacement(screws[0], "s12");
  const auto s13 = screwmesh::spec::read_displacement(screws[1], "s13");
  for (auto _ : state) benchmark::DoNotOptimize(screwmesh::geom::synthesize_rr(s12, s13));
}
BENCHMARK(BM_SynthesizeRRTsaiRoth);

}  // namespace
