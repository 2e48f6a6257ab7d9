// The largest runs the spec limits accept (docs/spec.md, "Limits"): the time and the peak memory
// of `screwmesh run` on the default task at the smallest chordal error its size allows (the
// triangle limit) and on one figure at the pixel-sample limit (16384 × 16384 × 4). Each runs the
// executable, so the peak is the whole run's, worker process included (getrusage of children).
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

// The default sample with `edit` applied, written to a scratch file.
fs::path spec_file(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in(fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "default.json");
  nlohmann::json spec = nlohmann::json::parse(in);
  edit(spec);
  const fs::path path = fs::temp_directory_path() / ("screwmesh-bench-" + name + ".json");
  std::ofstream(path) << spec.dump();
  return path;
}

void run_spec(benchmark::State& state, const fs::path& spec) {
  const fs::path out = fs::temp_directory_path() / "screwmesh-bench-limits-out";
  for (auto _ : state) {
    fs::remove_all(out);
    const std::string cmd = std::string(SCREWMESH_EXE) + " run '" + spec.string() + "' --out '" + out.string() + "' > /dev/null";
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("screwmesh run failed");
  }
  rusage children;
  getrusage(RUSAGE_CHILDREN, &children);
  state.counters["peak_MiB"] = double(children.ru_maxrss) / 1024.0;
  fs::remove_all(out);
}

// The default task (88.9 mm across) at a chordal error just above size / 40000.
void BM_LargestAcceptedMeshes(benchmark::State& state) {
  run_spec(state, spec_file("meshes", [](nlohmann::json& s) {
             s["figures"] = nlohmann::json::array();
             s["chordal_error_mm"] = 88.9 / 39900.0;
           }));
}
BENCHMARK(BM_LargestAcceptedMeshes)->Unit(benchmark::kSecond)->Iterations(1);

// One still of 16384 × 16384 pixels at 4 samples: 2^30 pixel samples, the limit of a run.
void BM_LargestAcceptedFigure(benchmark::State& state) {
  run_spec(state, spec_file("figure", [](nlohmann::json& s) {
             s["solids"] = nlohmann::json::array({"tetrahedron"});
             s["formats"] = nlohmann::json::array({"stl"});
             s["figures"] = nlohmann::json::array(
                 {{{"name", "big"}, {"preset", "perez-gracia-fig6.1"}, {"width", 16384}, {"height", 16384}, {"samples", 4}}});
           }));
}
BENCHMARK(BM_LargestAcceptedFigure)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
