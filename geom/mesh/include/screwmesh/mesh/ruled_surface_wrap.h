#pragma once
// ruled_surface_wrap: a closed solid around any ruled surface, by CGAL's 3D Alpha Wrapping.
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/mesh/ruled_surface.h"

namespace screwmesh::mesh {

// The alpha wrap (CGAL::alpha_wrap_3) of s's display surface (ruled_surface_mesh at
// chordal_error) with offset thickness / 2 and wrapping ball diameter alpha (mm, all > 0):
// closed, 2-manifold and intersection-free by CGAL's guarantee, for any ruled surface (no nodal
// line needed). It is the fallback for surfaces that are not right conoids: on a thin sheet its
// flat facets cut the offset, so the wall is locally much thinner than `thickness` unless
// alpha ≲ thickness / 2, and its cost grows as (area / alpha²) (see conoid_solid and the bench).
// Throws core::InputError ("thickness", "chordal_error", "alpha") for non-positive or non-finite values.
core::TriangleMesh ruled_surface_wrap(const RuledSurface& s, double thickness, double chordal_error,
                                      double alpha);

}  // namespace screwmesh::mesh
