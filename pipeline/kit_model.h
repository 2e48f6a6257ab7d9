#pragma once
// Internal: the solid "kit" — the linkage as four links for bolted joints, each laid out to print
// alone on the bed with no support at all, its design certified with the hardware (docs/spec.md,
// "Printing").
#include <vector>

#include "screwmesh/cad/step_writer.h"
#include "screwmesh/core/part.h"
#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/link_layout.h"
#include "screwmesh/pipeline/build_model.h"

namespace screwmesh::pipeline {

struct KitModel {
  std::vector<core::Part> parts;  // kit-link-1 … kit-link-4, each on its print face (not yet on the bed); none when refused
  std::vector<cad::StepSolid> exact;  // the same links' exact solids (format step), placed as parts
  KitReport report;
};

// The kit of the linkage (lengths in mm, its build pose at linkage.reference_angle), sized as
// `sizes` with holes for options.kit_screw, starting from the print-in-place `design` (searched
// again when the hardware does not turn free with it). Throws core::InputError("kit_screw", …)
// for an unknown size or a hole too large for the bosses.
KitModel kit_model(const geom::BennettLinkage& linkage, const geom::LinkSizes& sizes, const geom::LinkDesign& design,
                   const ModelOptions& options);

}  // namespace screwmesh::pipeline
