#pragma once
// Tsai and Roth's task (Perez Gracia 5.3.1) as the figure presets' tests draw it: the synthesis,
// its Bennett linkage and cylindroid, the half length of the drawn lines, and a grid mesh of the
// cylindroid (what the mesh module would hand over, unchecked).
#include <algorithm>
#include <cmath>

#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "simple_meshes.h"

namespace screwmesh::test {

struct TsaiRoth {
  geom::RRSynthesis syn = geom::synthesize_rr(
      geom::FiniteScrew::from_axis(geom::Line::from_point_direction(geom::Vec3::Zero(), geom::Vec3::UnitZ()),
                                   40 * M_PI / 180, 0.8),
      geom::FiniteScrew::from_axis(
          geom::Line::from_point_direction(geom::Vec3(0, 1, 0), geom::Vec3(0.5, 0, 0.8660254037844386)),
          70 * M_PI / 180, 0.6));
  geom::BennettLinkage linkage = geom::BennettLinkage::from_dyads(
      syn.dyads[0].world.fixed_axis, syn.dyads[0].world.moving_axis, syn.dyads[1].world.fixed_axis,
      syn.dyads[1].world.moving_axis, 1e-7);
  const geom::TwoScrewCylindroid& c = syn.cylindroid;
  double reach = 1.2 * std::max(linkage.a, linkage.b);

  // A grid of the canonical cylindroid z = A sin 2θ over t ∈ [−reach, reach].
  core::TriangleMesh surface(int nt = 90, int nr = 20) const {
    return grid_mesh(nt, nr, [&](int i, int j) {
      const double th = M_PI * i / nt - 0.5 * M_PI, t = reach * (2.0 * j / nr - 1.0);
      return c.principal_frame.apply_point(
          geom::Vec3(t * std::cos(th), t * std::sin(th), c.amplitude * std::sin(2 * th)));
    });
  }
};

}  // namespace screwmesh::test
