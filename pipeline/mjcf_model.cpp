// The MuJoCo model of the linkage (mjcf_model.h).
#include "mjcf_model.h"

#include <cmath>

#include "screwmesh/figures/figure_palette.h"
#include "screwmesh/mesh/mass_properties.h"

namespace screwmesh::pipeline {
namespace {

const figures::FigurePalette kPalette;

// g/cm³ to kg/mm³.
constexpr double kKgPerMm3PerGPerCm3 = 1e-6;

// The drive's servo: its natural frequency on the moving links' inertia about joint 1 at the
// build pose, fast beside a turn in seconds and slow beside the 0.5 ms step.
constexpr double kDriveHz = 10.0;

export_::MjcfInertial inertial_of(const core::TriangleMesh& mesh, double density_kg_mm3) {
  const mesh::MassProperties p = mesh::mass_properties(mesh);
  return {p.volume * density_kg_mm3, p.centroid, p.inertia * density_kg_mm3};
}

// Links 1-3's inertia about joint 1 (kg·mm²), each about its centroid moved to the axis.
double inertia_about(const export_::MjcfLinkage& m, const geom::Line& axis) {
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const export_::MjcfInertial& in = m.links[i].inertial;
    const double r = axis.distance_to(in.com_mm);
    sum += axis.direction.dot(in.inertia_kg_mm2 * axis.direction) + in.mass_kg * r * r;
  }
  return sum;
}

}  // namespace

export_::MjcfLinkage mjcf_linkage(const mesh::BennettLinkParts& links, const ModelOptions& options) {
  export_::MjcfLinkage m;
  const double density = options.mjcf_density_g_cm3 * kKgPerMm3PerGPerCm3;
  for (int i = 0; i < 4; ++i) {
    m.links[i] = {{"link-" + std::to_string(i + 1), links.links[i], kPalette.links[i]},
                  links.layout.links[i],
                  inertial_of(links.links[i], density)};
  }
  m.axes = links.layout.axes;
  m.joint_centre = links.layout.centre;
  m.damping_nms = options.mjcf_damping_nms;
  m.friction_nm = options.mjcf_friction_nm;
  const double omega = 2.0 * M_PI * kDriveHz;
  m.drive_kp_nm = inertia_about(m, m.axes[0]) * 1e-6 * omega * omega;  // kg·mm² → kg·m²
  return m;
}

}  // namespace screwmesh::pipeline
