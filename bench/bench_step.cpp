// Format step on the default sample's links (Tsai and Roth's task at 20 mm per unit, the design
// search's layout): the four links' exact B-reps built (OCCT's fusion) and written as STEP, one
// file each, and the bytes written. One core (the writer writes one file at a time).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "default_linkage.h"
#include "screwmesh/cad/step_writer.h"
#include "screwmesh/geom/link_design_search.h"
#include "screwmesh/geom/link_solid.h"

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

}  // namespace
