#pragma once
// mass_properties: the volume, centroid and inertia tensor of a closed solid mesh of unit
// density, by the divergence theorem over the signed tetrahedra its triangles span with a
// reference point (exact for the polyhedron). What a simulator needs of a printed link.
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

struct MassProperties {
  double volume = 0.0;                    // mm³ (signed: negative for an inward mesh)
  geom::Vec3 centroid = geom::Vec3::Zero();  // mm, the mesh's frame
  geom::Mat3 inertia = geom::Mat3::Zero();   // mm⁵: ∫ (|r|² I − r rᵀ) dV about the centroid, the
                                             // mesh's axes; times a density it is an inertia tensor
};

// The mass properties of a closed, outward-oriented mesh (mm). An open mesh gives a number that
// depends on the reference point: check the mesh first (mesh_validity.h).
MassProperties mass_properties(const core::TriangleMesh& mesh);

}  // namespace screwmesh::mesh
