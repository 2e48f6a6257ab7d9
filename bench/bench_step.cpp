// Format step on the default sample's links (Tsai and Roth's task at 20 mm per unit, the design
// search's layout): the four links' exact B-reps built (OCCT's fusion) and written as STEP, one
// file each, and the bytes written. One core (the writer writes one file at a time). And the
// same for the default sample's kit (four files: hulls fused, holes cut), clearance coupon and
// tetrahedron, their exact solids as the run makes them (pipeline::build_model, untimed).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "default_linkage.h"
#include "screwmesh/cad/step_writer.h"
#include "screwmesh/geom/link_design_search.h"
#include "screwmesh/geom/link_solid.h"
#include "screwmesh/spec/run_spec.h"
#include "screwmesh/pipeline/build_model.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::geom;

// The default sample's layout, as the design search finds it (bench_link_design.cpp).
LinkLayout default_layout() {
  const BennettLinkage l = bench::default_linkage();
  return search_link_design(l, size_links(link_lengths(l.at(l.reference_angle).axes))).layout;
}

void BM_StepOfDefaultLinks(benchmark::State& state) {
  const LinkLayout layout = default_layout();
  const auto dir = std::filesystem::temp_directory_path() / ("screwmesh-bench-step-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    core::AtomicOutput out;
    for (int i = 0; i < 4; ++i) {
      const std::string name = "link-" + std::to_string(i + 1);
      const cad::StepSolid solid{name, link_solid(layout, i)};
      cad::write_step(std::span(&solid, 1), name, dir / (name + ".step"), out);
    }
    out.commit();
    bytes = 0;
    for (int i = 0; i < 4; ++i) bytes += std::filesystem::file_size(dir / ("link-" + std::to_string(i + 1) + ".step"));
  }
  std::filesystem::remove_all(dir);
  state.counters["step_bytes"] = double(bytes);
}
BENCHMARK(BM_StepOfDefaultLinks)->Unit(benchmark::kMillisecond);

// The default sample's model (samples/default.json, read as `run` reads it) with the solids that
// the next benchmarks write.
const pipeline::Model& default_model() {
  static const pipeline::Model m = [] {
    std::ifstream in(std::string(SCREWMESH_SOURCE_DIR) + "/samples/default.json");
    pipeline::Job job = spec::parse_run_spec(nlohmann::json::parse(in)).job;
    job.model.solids = {pipeline::Solid::tetrahedron, pipeline::Solid::clearance_coupon, pipeline::Solid::kit};
    job.model.kit_allow_support = true;
    return pipeline::build_model(job.task, job.model);
  }();
  return m;
}

// The STEP files of the model's parts whose names start with `prefix`, and their bytes.
void step_of_parts(benchmark::State& state, const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() / ("screwmesh-bench-step-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<std::string> names;
  for (const auto& [name, solids] : default_model().exact)
    if (name.rfind(prefix, 0) == 0) names.push_back(name);
  if (names.empty()) {
    const auto& kit = default_model().report.kit;
    state.SkipWithError(("no exact solid " + prefix + (kit ? " (kit: " + kit->refusal + ")" : "")).c_str());
    return;
  }
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    core::AtomicOutput out;
    for (const std::string& name : names) cad::write_step(default_model().exact.at(name), name, dir / (name + ".step"), out);
    out.commit();
    bytes = 0;
    for (const std::string& name : names) bytes += std::filesystem::file_size(dir / (name + ".step"));
  }
  std::filesystem::remove_all(dir);
  state.counters["step_bytes"] = double(bytes);
  state.counters["files"] = double(names.size());
}
void BM_StepOfDefaultKit(benchmark::State& state) { step_of_parts(state, "kit-link-"); }
void BM_StepOfDefaultCoupon(benchmark::State& state) { step_of_parts(state, "clearance-coupon"); }
void BM_StepOfDefaultTetrahedron(benchmark::State& state) { step_of_parts(state, "tetrahedron"); }
BENCHMARK(BM_StepOfDefaultKit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepOfDefaultCoupon)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepOfDefaultTetrahedron)->Unit(benchmark::kMillisecond);

}  // namespace
