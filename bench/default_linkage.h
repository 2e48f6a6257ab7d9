#pragma once
// default_linkage: the default sample's linkage (samples/default.json, Tsai and Roth's task,
// Perez Gracia §5.3.1) at the model scale of 20 mm per unit, for the benchmarks.
#include <cmath>

#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/geom/rr_synthesis.h"

namespace screwmesh::bench {

// The relative screws S12 and S13 of the sample, their dyads' Bennett linkage times 20 mm.
inline geom::BennettLinkage default_linkage() {
  using geom::Line;
  constexpr double kDeg = M_PI / 180;
  const auto s12 = geom::FiniteScrew::from_axis(Line::from_point_direction({0, 0, 0}, {0, 0, 1}), 40 * kDeg, 0.8);
  const auto s13 = geom::FiniteScrew::from_axis(
      Line::from_point_direction({0, 1, 0}, {std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}), 70 * kDeg, 0.6);
  const geom::RRSynthesis syn = geom::synthesize_rr(s12, s13);
  auto mm = [](const Line& l) { return Line{l.direction, 20.0 * l.moment}; };
  const auto& d1 = syn.dyads[0].world, &d2 = syn.dyads[1].world;
  return geom::BennettLinkage::from_dyads(mm(d1.fixed_axis), mm(d1.moving_axis), mm(d2.fixed_axis), mm(d2.moving_axis),
                                          1e-7);
}

}  // namespace screwmesh::bench
