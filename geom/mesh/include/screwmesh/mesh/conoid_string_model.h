#pragma once
// conoid_string_model: a cylindroid as a string model — generator rods fused to a nodal-line rod.
#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/mesh/ruled_surface.h"

namespace screwmesh::mesh {

// Lengths in mm at the model scale.
struct StringModelOptions {
  int generators = 24;          // rods at the midpoints of that many equal steps of u
  double rod_radius = 0.5;      // generator rods
  double nodal_radius = 0.0;    // the nodal-line rod; 0 = 1.6 × rod_radius (never equal: equal
                                // crossing cylinders touch tangentially)
  double chordal_error = 0.02;  // of the rods' polygons
};

// One closed, 2-manifold, outward, self-intersection-free solid: a rod along every chosen
// generator of s over [t0, t1] and a rod along nodal_line (world) over the heights where those
// generators cross it, extended by the nodal radius; fused by corefinement (mesh_union). Every
// generator of a right conoid crosses its nodal line, so the model is one piece when t0 < 0 < t1
// by more than the nodal radius. Throws core::InputError ("generators", "rod_radius",
// "nodal_radius", "chordal_error") for bad values, ("t") when the rods would not reach across the
// nodal rod, and those of conoid_slab's nodal-line check ("nodal_line").
core::TriangleMesh conoid_string_model(const RuledSurface& s, const geom::Line& nodal_line,
                                       const StringModelOptions& options);

}  // namespace screwmesh::mesh
