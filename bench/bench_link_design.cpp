// The link design of the default sample's linkage (Tsai and Roth's task, Perez Gracia §5.3.1, at
// the model scale of 20 mm per unit): the certified clearance sweep over its full cycle, and the
// whole design search. Both on one core (geom uses no threads).
#include <benchmark/benchmark.h>

#include <cmath>

#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/geom/link_design_search.h"
#include "screwmesh/geom/rr_synthesis.h"

namespace {

using namespace screwmesh::geom;

constexpr double kDeg = M_PI / 180;

// samples/default.json: the relative screws S12 and S13, the dyads' linkage times 20 mm.
BennettLinkage default_linkage() {
  const auto s12 = FiniteScrew::from_axis(Line::from_point_direction({0, 0, 0}, {0, 0, 1}), 40 * kDeg, 0.8);
  const auto s13 = FiniteScrew::from_axis(
      Line::from_point_direction({0, 1, 0}, {std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}), 70 * kDeg, 0.6);
  const RRSynthesis syn = synthesize_rr(s12, s13);
  auto mm = [](const Line& l) { return Line{l.direction, 20.0 * l.moment}; };
  const auto& d1 = syn.dyads[0].world, &d2 = syn.dyads[1].world;
  return BennettLinkage::from_dyads(mm(d1.fixed_axis), mm(d1.moving_axis), mm(d2.fixed_axis), mm(d2.moving_axis), 1e-7);
}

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
