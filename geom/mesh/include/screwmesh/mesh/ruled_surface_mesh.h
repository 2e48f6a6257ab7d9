#pragma once
// ruled_surface_mesh: the display surface of a ruled surface (open, for two-sided rendering).
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/mesh/ruled_surface_sampling.h"

namespace screwmesh::mesh {

// The (u, t) grid of sampling as triangles: vertex i·|t| + j is s.point(u[i], t[j]) exactly (world
// coordinates, length unit); each grid cell gives two triangles counter-clockwise about
// ∂S/∂u × ∂S/∂t. Open and, for a self-intersecting surface such as a cylindroid, self-intersecting:
// for figures, not for printing (see ruled_surface_solid).
core::TriangleMesh ruled_surface_mesh(const RuledSurface& s, const RuledSurfaceSampling& sampling);

// The same on sample_ruled_surface(s, chordal_error).
core::TriangleMesh ruled_surface_mesh(const RuledSurface& s, double chordal_error);

}  // namespace screwmesh::mesh
