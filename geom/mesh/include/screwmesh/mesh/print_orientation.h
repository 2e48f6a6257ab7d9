#pragma once
// print_orientation: the way up of a solid that needs the least support on a printer (FDM, bed
// z = 0, +Z up), measured as the area of its overhangs.
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/geom/rigid_transform.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {

// The overhang area (mm²) of mesh resting with the unit vector `down` pointing to the bed: the
// area of the triangles that face down more steeply than max_overhang_deg from the vertical
// (outward normal within 90° − max_overhang_deg of `down`, i.e. n·down > sin(max_overhang_deg)),
// less those lying on the bed (every corner within 1e-6 of the solid's size of its lowest
// point). A slicer would put support under this area.
double overhang_area(const core::TriangleMesh& mesh, const geom::Vec3& down, double max_overhang_deg = 45.0);

// The chosen orientation and what it costs.
struct PrintOrientation {
  geom::RigidTransform placement;  // onto the bed (onto_bed of the chosen down direction)
  geom::Vec3 down = -geom::Vec3::UnitZ();  // the chosen direction to the bed, in mesh's frame
  double overhang_area = 0.0;      // mm², as overhang_area measures it at 45°
  double contact_area = 0.0;       // mm² on the bed
  double height = 0.0;             // mm above the bed
};

// Among the `candidates` largest planes of mesh's convex hull (hull_planes) and the `candidates`
// hull planes of largest contact_area (at least 1 mm²), the one to rest on
// that leaves the least overhang_area at 45°, ties (within 0.1 % of the surface area) to the
// lower height, then to the larger contact area; a plane that touches the solid over at least
// 1 mm² (contact_area) always before one that does not (the first layer needs an area). Throws core::InputError("mesh", …) for a mesh
// that spans no volume.
PrintOrientation print_orientation(const core::TriangleMesh& mesh, int candidates = 32);

}  // namespace screwmesh::mesh
