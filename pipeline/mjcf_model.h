#pragma once
// Internal: the solid "mjcf" — the linkage as a MuJoCo model, its links' masses and inertias from
// their meshes at the options' density (docs/spec.md, "MuJoCo").
#include "screwmesh/export/write_mjcf.h"
#include "screwmesh/mesh/bennett_link_parts.h"
#include "screwmesh/pipeline/build_model.h"

namespace screwmesh::pipeline {

// The MJCF model of the links (world frame at the build pose, mm), with options.mjcf_density_g_cm3,
// mjcf_damping_nms and mjcf_friction_nm.
export_::MjcfLinkage mjcf_linkage(const mesh::BennettLinkParts& links, const ModelOptions& options);

}  // namespace screwmesh::pipeline
