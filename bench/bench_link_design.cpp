// The link design of the default sample's linkage (Tsai and Roth's task, Perez Gracia §5.3.1, at
// the model scale of 20 mm per unit): the certified clearance sweep over its full cycle, and the
// whole design search. Both on one core (geom uses no threads).
#include <benchmark/benchmark.h>

#include <cmath>

#include "default_linkage.h"
#include "screwmesh/geom/link_design_search.h"

namespace {

using namespace screwmesh::geom;
using screwmesh::bench::default_linkage;

LinkSizes sizes_of(const BennettLinkage& l) { return size_links(link_lengths(l.at(l.reference_angle).axes)); }

void BM_CertifiedFullCycle(benchmark::State& state) {
  const BennettLinkage l = default_linkage();
  const LinkDesignResult found = search_link_design(l, sizes_of(l));
  std::size_t queries = 0;
  for (auto _ : state) {
    const LinkClearance c = link_clearance(l, found.layout);
    queries = c.distance_queries;
    benchmark::DoNotOptimize(c.free_ranges.data());
  }
  state.counters["full_turn"] = found.clearance.full_turn;
  state.counters["gjk_queries"] = double(queries);
}
BENCHMARK(BM_CertifiedFullCycle)->Unit(benchmark::kMillisecond);

void BM_LinkDesignSearch(benchmark::State& state) {
  const BennettLinkage l = default_linkage();
  const LinkSizes sizes = sizes_of(l);
  std::size_t tried = 0;
  for (auto _ : state) {
    const LinkDesignResult r = search_link_design(l, sizes);
    tried = r.designs_tried;
    benchmark::DoNotOptimize(r.layout.links[0].data());
  }
  state.counters["designs_tried"] = double(tried);
}
BENCHMARK(BM_LinkDesignSearch)->Unit(benchmark::kMillisecond);

}  // namespace
