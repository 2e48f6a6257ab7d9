#include "screwmesh/geom/generator_combination.h"

#include <cmath>

#include "screwmesh/core/error.h"

namespace screwmesh::geom {

GeneratorCombination combine_generators(const FiniteScrewCylindroid& fsc, double alpha1, double mu1,
                                        double alpha2, double mu2, double r4) {
  GeneratorCombination out;
  out.screw = mu1 * fsc.unit_screw(alpha1, r4) + mu2 * fsc.unit_screw(alpha2, r4);
  const Mat3& axes = fsc.sticher_to_world().rotation;
  // eq. (36): the direction stays in Sticher's x-z plane, (X, 0, Z).
  double x = out.screw.re.dot(axes.col(0)), z = out.screw.re.dot(axes.col(2));
  const double k = std::hypot(x, z);
  if (!(k > 1e-14 * (std::abs(mu1) + std::abs(mu2))))
    throw core::InputError("mu", "the combination has no direction (μ = 0 or opposite equal generators)");
  // Orient like the generators themselves (n·x̂ ≥ 0), as the paper writes n13 = f (1, 0, e3).
  const double sign = (x > 0.0 || (x == 0.0 && z > 0.0)) ? 1.0 : -1.0;
  x *= sign;
  z *= sign;
  out.slope = z / x;  // eq. (37)
  out.alpha = fsc.alpha_of_direction_angle(std::atan2(z, x));
  out.normalising_factor = x / k;
  const DualVector unit = (sign / out.screw.re.norm()) * out.screw;
  out.direction = unit.re;
  out.point = unit.re.cross(unit.du);
  out.pitch = unit.re.dot(unit.du);
  out.translation = out.direction.dot(fsc.v2() - fsc.v1());
  out.angle_from_pitch = 2.0 * std::atan(out.translation / (2.0 * (out.pitch - r4)));  // eq. (33)
  out.angle = fsc.angle(out.alpha);
  return out;
}

}  // namespace screwmesh::geom
