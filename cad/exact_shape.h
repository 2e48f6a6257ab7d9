#pragma once
// exact_shape: a cad::StepSolid as an OCCT solid — the one translation-unit-private bridge from
// geom's plain numbers to a B-rep. Only cad/*.cpp include this header (it includes OCCT's).
#include <TopoDS_Solid.hxx>

#include "screwmesh/cad/step_writer.h"

namespace screwmesh::cad {

// The fusion of the solid's rods (exact cylinders), turned profiles (revolved polygons: planes,
// cylinders and cones) and polyhedra (planes), its coplanar and co-cylindrical faces merged, then placed (mm). Throws
// core::Error (internal) naming the solid when a boolean fails or the result is not one valid closed solid.
TopoDS_Solid exact_shape(const StepSolid& solid);

}  // namespace screwmesh::cad
