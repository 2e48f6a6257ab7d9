#pragma once
// Seeded random Bennett linkages built from their tetrahedron (Yu 1981; Perez Gracia §4.5-4.6),
// independently of the synthesis: a skew quadrilateral A-D-C-B with opposite sides equal and a 2-fold
// axis Z, joint axes through the vertices normal to the two links there. The coupler is moved to any
// input angle by solving the loop for the coupler angle from the dual angle between H and the moved V
// (real and dual parts: two linear equations in cos φ, sin φ).
#include <array>
#include <cmath>

#include "random_geometry.h"
#include "screwmesh/geom/dual_vector.h"
#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::test {

using geom::DualNumber;
using geom::DualVector;
using geom::Line;
using geom::RigidTransform;

struct TestBennett {
  // Joint axes in the tetrahedron frame at the reference configuration: fixed G, H; moving W, V.
  Line g, w, v, h;

  // Tetrahedron with half diagonals a, b, height c, angle κ between the diagonals: G through
  // A = (a cos κ/2, a sin κ/2, −c/2), W through D = (b cos κ/2, −b sin κ/2, c/2), V and H through the
  // half-turn images C = Rz(π)A and B = Rz(π)D.
  static TestBennett from_tetrahedron(double a, double b, double c, double kappa) {
    const double k = std::cos(0.5 * kappa), s = std::sin(0.5 * kappa);
    const Vec3 A(a * k, a * s, -0.5 * c), D(b * k, -b * s, 0.5 * c);
    const Vec3 C(-A.x(), -A.y(), A.z()), B(-D.x(), -D.y(), D.z());
    auto axis = [](const Vec3& p, const Vec3& left, const Vec3& right) {
      return Line::from_point_direction(p, (left - p).cross(right - p));
    };
    return {axis(A, D, B), axis(D, C, A), axis(C, B, D), axis(B, A, C)};
  }

  // The coupler displacement Rot_G(θ) Rot_W(φ(θ)) from the reference configuration. closure gets
  // |cos²φ + sin²φ − 1| of the linear solve, a measure of how exactly the loop closed.
  RigidTransform coupler(double theta, double* closure = nullptr) const {
    const RigidTransform rg = RigidTransform::rotation_about(g, theta);
    const DualVector hh = DualVector::from_line(h);
    auto f = [&](double phi) {
      const Line moved = (rg * RigidTransform::rotation_about(w, phi)).apply(v);
      return hh.dot(DualVector::from_line(moved));
    };
    const DualNumber target = hh.dot(DualVector::from_line(v));
    const DualNumber f0 = f(0.0), fpi = f(M_PI), fhalf = f(0.5 * M_PI);
    const DualNumber a0 = {0.5 * (f0.re + fpi.re), 0.5 * (f0.du + fpi.du)};
    const DualNumber a1 = {0.5 * (f0.re - fpi.re), 0.5 * (f0.du - fpi.du)};
    const DualNumber a2 = {fhalf.re - a0.re, fhalf.du - a0.du};
    Eigen::Matrix2d m;
    m << a1.re, a2.re, a1.du, a2.du;
    const Eigen::Vector2d cs = m.inverse() * Eigen::Vector2d(target.re - a0.re, target.du - a0.du);
    if (closure) *closure = std::abs(cs.squaredNorm() - 1.0);
    return rg * RigidTransform::rotation_about(w, std::atan2(cs(1), cs(0)));
  }
};

}  // namespace screwmesh::test
