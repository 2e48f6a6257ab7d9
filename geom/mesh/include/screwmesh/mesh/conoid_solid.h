#pragma once
// conoid_solid: the printable solid of a cylindroid (any right conoid), valid although the surface
// passes through itself along its nodal segment.
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/mesh/ruled_surface.h"

namespace screwmesh::mesh {

// How to make a conoid's solid (lengths in mm at the model scale).
struct SolidOptions {
  double thickness = 1.0;       // normal thickness of the thickened surface
  double chordal_error = 0.05;  // of the sampled surface (sample_ruled_surface)
  double hub_radius = 0.0;      // radius of the rod about the nodal line; 0 = 2 × thickness
};

// One closed, 2-manifold, outward, self-intersection-free solid of s, a right conoid about
// nodal_line (world; every generator meets it at right angles — both cylindroids):
//   hub  — a rod of hub_radius about the nodal line, over the heights where the surface comes
//          within 0.75 hub_radius of it (the nodal segment, its pinch points, the crossing
//          sheets: everything near the self-intersection);
//   slab — the graph part beyond 0.75 hub_radius thickened along the nodal line (conoid_slab),
//          a solid by construction whatever the curvature;
// fused by CGAL corefinement (mesh_union). The slab's inner walls lie strictly inside the hub and
// its top and bottom cross the hub's side transversally, so the two never touch tangentially or
// share a face. Partial ranges that stay away from the nodal line need no hub and no union.
// Throws core::InputError: ("thickness", "chordal_error", "hub_radius") for non-positive or
// non-finite values, and those of conoid_slab.
core::TriangleMesh conoid_solid(const RuledSurface& s, const geom::Line& nodal_line,
                                const SolidOptions& options);

}  // namespace screwmesh::mesh
