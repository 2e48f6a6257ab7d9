#include "screwmesh/geom/design_equations.h"

#include <algorithm>
#include <cmath>

namespace screwmesh::geom {

PrincipalScrewPlace PrincipalScrewPlace::from_screw(const FiniteScrew& s) {
  return {std::atan2(s.axis.y(), s.axis.x()), s.point.z(), s.angle, s.translation};
}

double DesignResiduals::max_abs() const {
  double m = 0.0;
  for (int i = 0; i < 2; ++i)
    m = std::max({m, std::abs(rotation[i]), std::abs(translation[i]), std::abs(cylindroid[i])});
  return m;
}

DesignResiduals design_residuals(const ModifiedYu& y, const std::array<PrincipalScrewPlace, 2>& s) {
  const double a = y.a, b = y.b, c = y.c;
  const double k = std::cos(0.5 * y.kappa), sk = std::sin(0.5 * y.kappa);
  DesignResiduals r;
  for (int i = 0; i < 2; ++i) {
    const double sd = std::sin(s[i].delta), cd = std::cos(s[i].delta);
    // algeq2 of §4.7.2 as printed (algeq1 is the same with δ1, θ12; docs/conventions.md, misprint 7)
    const std::array<double, 6> num_terms = {
        8 * c * b * b * sd * k * a,          -8 * c * b * b * sd * k * k * k * a,
        -8 * c * b * b * k * k * cd * a * sk, 8 * b * k * k * a * a * sk * cd * c,
        8 * b * k * a * a * sd * c,          -8 * b * k * k * k * a * a * sd * c};
    const std::array<double, 5> den_terms = {
        -16 * b * b * k * k * a * a, 16 * b * b * k * k * k * k * a * a, 4 * c * c * b * a,
        -4 * c * c * b * a * cd * cd, -4 * c * c * b * a * k * k};
    double num = 0, den = 0, num_size = 0, den_size = 0;
    for (double t : num_terms) num += t, num_size += std::abs(t);
    for (double t : den_terms) den += t, den_size += std::abs(t);
    const double h = 0.5 * s[i].angle, sh = std::sin(h), ch = std::cos(h);
    // tan(θ/2) + num/den = 0 times cos(θ/2) den, relative to the size of its terms: finite at
    // half turns, and a backward error even where the tetrahedron is nearly flat and num, den → 0.
    const double size = std::abs(sh) * den_size + std::abs(ch) * num_size;
    r.rotation[i] = size > 0.0 ? (sh * den + ch * num) / size : 0.0;
    // algeq3, algeq4
    r.translation[i] = 0.5 * s[i].slide - cd * (-b * k + a * k) - sd * (b * sk + a * sk);
    // eq. (4.20)
    r.cylindroid[i] = c * std::sin(2.0 * s[i].delta) + 2.0 * s[i].d * std::sin(y.kappa);
  }
  return r;
}

}  // namespace screwmesh::geom
