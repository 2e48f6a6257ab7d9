#include "screwmesh/geom/bennett_tetrahedron.h"

#include <cmath>
#include <complex>

#include "screwmesh/geom/common_normal.h"

namespace screwmesh::geom {

Line BennettTetrahedron::fixed_axis() const {  // eq. (4.18)
  const double s = std::sin(0.5 * kappa), k = std::cos(0.5 * kappa);
  const Vec3 d(2 * b * c * s, 2 * b * c * k, 4 * a * b * k * s);
  const Vec3 m(b * k * (4 * a * a * s * s + c * c), -b * s * (4 * a * a * k * k + c * c),
               2 * a * b * c * (k * k - s * s));
  return Line::from_plucker(d, m);
}

Line BennettTetrahedron::moving_axis() const {  // eq. (4.19)
  const double s = std::sin(0.5 * kappa), k = std::cos(0.5 * kappa);
  const Vec3 d(-2 * a * c * s, 2 * a * c * k, 4 * a * b * k * s);
  const Vec3 m(-a * k * (4 * b * b * s * s + c * c), -a * s * (4 * b * b * k * k + c * c),
               2 * a * b * c * (k * k - s * s));
  return Line::from_plucker(d, m);
}

BennettTetrahedron BennettTetrahedron::second_dyad() const { return {b, a, -c, 2.0 * M_PI - kappa}; }

std::array<Vec3, 4> BennettTetrahedron::vertices() const {
  const double s = std::sin(0.5 * kappa), k = std::cos(0.5 * kappa), h = 0.5 * c;
  return {Vec3(a * k, a * s, -h), Vec3(b * k, -b * s, h), Vec3(-a * k, -a * s, -h), Vec3(-b * k, b * s, h)};
}

namespace {
// How far apart two lines are in Plücker coordinates, ignoring their sense (a joint axis has none).
double line_distance(const Line& p, const Line& q) {
  const auto d = [&](const Line& r) {
    return std::max((p.direction - r.direction).norm(), (p.moment - r.moment).norm());
  };
  return std::min(d(q), d(q.reversed()));
}
}  // namespace

BennettTetrahedron BennettTetrahedron::from_dyad(const Line& fixed, const Line& moving, double* residual) {
  // A and B are the feet of the common normal of G and W: A = (a e^{iκ/2}, −c/2), B = (b e^{−iκ/2}, c/2).
  const CommonNormal n = common_normal(fixed, moving);
  const std::complex<double> za(n.foot_a.x(), n.foot_a.y()), zb(n.foot_b.x(), n.foot_b.y());
  // za² and conj(zb)² both point along e^{iκ}; their sum keeps κ when either diagonal is short
  double kappa = std::arg(za * za + std::conj(zb) * std::conj(zb));
  if (kappa < 0.0) kappa += 2.0 * M_PI;
  const std::complex<double> half = std::polar(1.0, 0.5 * kappa);
  BennettTetrahedron t{(za * std::conj(half)).real(), (zb * half).real(), n.foot_b.z() - n.foot_a.z(), kappa};
  if (residual) *residual = std::max(line_distance(t.fixed_axis(), fixed), line_distance(t.moving_axis(), moving));
  return t;
}

}  // namespace screwmesh::geom
