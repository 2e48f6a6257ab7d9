#pragma once
// write_step: exact B-rep solids (planes, cylinders, cones) as one STEP file (AP214, millimetres)
// through OpenCASCADE, built from the same geom::ExactSolid as the meshes. The header speaks
// geom's plain types; OCCT stays in cad/*.cpp.
#include <filesystem>
#include <span>
#include <string>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/geom/exact_solid.h"
#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::cad {

// One solid of a STEP file: its name (the MANIFOLD_SOLID_BREP's, "link-1"), its exact shape and
// the rigid motion (mm) that places it, as the mesh file places the same part.
struct StepSolid {
  std::string name;
  geom::ExactSolid solid;
  geom::RigidTransform placement = geom::RigidTransform::identity();
};

// Writes the solids to `path` as one STEP file whose product is named `product`: each solid the
// fusion of its rods, turned profiles and polyhedra, one named solid per entry, in millimetres. The header's
// time stamp and names are fixed, so that the same solids write the same bytes. Staged in `out`
// (nothing appears until out.commit()). Any thread: OCCT's writer settings are global, so one
// file is written at a time. Throws core::Error of kind internal, naming the solid or the path,
// when OCCT cannot make or write a solid (a boolean that failed, a shape BRepCheck finds invalid).
void write_step(std::span<const StepSolid> solids, const std::string& product, const std::filesystem::path& path,
                core::AtomicOutput& out);

// The volume (mm³) of the exact solid, placed: for tests and the bench, from the same B-rep.
double exact_volume(const StepSolid& solid);

}  // namespace screwmesh::cad
