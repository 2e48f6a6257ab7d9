#pragma once
// sample_ruled_surface: where to cut a ruled surface so that its triangulation is within a chordal
// error of the exact surface.
#include <vector>

#include "screwmesh/mesh/ruled_surface.h"

namespace screwmesh::mesh {

// The grid of a ruled surface's tessellation: generator parameters u (increasing, from u0 to u1)
// and distances t along every generator (increasing, uniform, from t0 to t1). Every grid point is
// an exact point of the surface.
struct RuledSurfaceSampling {
  std::vector<double> u;
  std::vector<double> t;
};

// Samples s so that the triangles of the (u, t) grid, split along one diagonal, stay within
// chordal_error (length unit, > 0) of the exact surface: u is refined by bisection until the
// mid-generator of every interval deviates from the chord of its end generators by at most
// chordal_error / 2 at both ends t0, t1 (the deviation is affine in t, so its norm peaks at an
// end), and until consecutive directions differ by at most the chord that keeps the twist term of
// the triangles within the other half. Intervals shrink wherever the generators turn or move fast
// (e.g. near α = ±π on a finite screw cylindroid); a discontinuous generator stops bisecting at
// 1e-12 of the u range. Throws core::InputError ("chordal_error") for a non-positive or
// non-finite error, ("u", "t") for empty or non-finite ranges.
RuledSurfaceSampling sample_ruled_surface(const RuledSurface& s, double chordal_error);

}  // namespace screwmesh::mesh
