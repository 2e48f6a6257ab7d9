#pragma once
// conoid_slab: the thickened part of a right conoid (every cylindroid) away from its nodal line.
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/mesh/ruled_surface.h"

namespace screwmesh::mesh {

// A slab and what a hub around the nodal line must cover to complete it (lengths in mm).
struct ConoidSlab {
  core::TriangleMesh mesh;  // closed, outward; empty when the whole surface lies within inner_radius
  double hub_z_min = 0.0, hub_z_max = 0.0;  // along the nodal line from its point(): the heights a
                                            // hub must enclose (the slab's inner walls, the core)
  bool needs_hub = false;  // the surface comes within inner_radius of the nodal line
};

// The slab of s beyond inner_radius from its nodal line, of normal thickness `thickness`.
// s must be a right conoid about nodal_line (world): every generator meets it at right angles
// (both cylindroids do); core::InputError ("nodal_line") otherwise, and ("u") if the generators
// turn about it non-monotonically or through more than a half turn. Off the nodal line the surface
// is the graph z = f(ρ, φ) over a plane normal to it (ρ > 0 the distance, φ the turn of the
// generator), so thickening along the nodal line, by ± (thickness/2) √(1 + (∂z/∂φ)²/ρ²) (the
// normal thickness to first order), is a solid by construction: top and bottom are graphs over one
// planar triangulation (a zipper between consecutive generators, ρ ≥ inner_radius) and the walls
// stand on its boundary. The vertical half-thickness is frozen at its value at hub_radius
// (≥ inner_radius) inside it, where the hub hides it. Sampling: sample_ruled_surface(s, chordal_error).
ConoidSlab conoid_slab(const RuledSurface& s, const geom::Line& nodal_line, double thickness,
                       double chordal_error, double inner_radius, double hub_radius);

}  // namespace screwmesh::mesh
