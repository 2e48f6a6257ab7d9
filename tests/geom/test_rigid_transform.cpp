// Rigid transforms on lines and screws (SCREWTRANS) and the checked construction from a matrix.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/core/error.h"

namespace screwmesh::geom {
using screwmesh::core::InputError;
namespace {

double dv_distance(const DualVector& a, const DualVector& b) { return (a.re - b.re).norm() + (a.du - b.du).norm(); }

TEST(RigidTransform, ScrewTransRoundTripAndComposition) {
  test::RandomGeometry rnd(60);
  for (int i = 0; i < 10000; ++i) {
    const RigidTransform a = rnd.transform(5), b = rnd.transform(5);
    const DualVector s = DualVector::from_axis_pitch(rnd.line(5), rnd.uniform(-3, 3), rnd.uniform(0.2, 3));
    ASSERT_LE(dv_distance(a.inverse().apply(a.apply(s)), s), 1e-12);
    ASSERT_LE(dv_distance((a * b).apply(s), a.apply(b.apply(s))), 1e-12);
    // a coordinate change keeps magnitude and pitch, and moves the axis like a line
    const DualVector m = a.apply(s);
    ASSERT_NEAR(m.pitch(), s.pitch(), 1e-12);
    ASSERT_NEAR(m.magnitude().re, s.magnitude().re, 1e-13);
    const Line moved = a.apply(s.axis());
    ASSERT_LE((m.axis().direction - moved.direction).norm() + (m.axis().moment - moved.moment).norm(), 1e-12);
    // and dot and cross products of screws are invariant
    const DualVector t = DualVector::from_axis_pitch(rnd.line(5), rnd.uniform(-3, 3));
    const DualNumber d0 = s.dot(t), d1 = a.apply(s).dot(a.apply(t));
    ASSERT_NEAR(d0.re, d1.re, 1e-12);
    ASSERT_NEAR(d0.du, d1.du, 1e-11);
    ASSERT_LE(dv_distance(a.apply(s.cross(t)), a.apply(s).cross(a.apply(t))), 1e-11);
  }
}

TEST(RigidTransform, ConjugateDisplacementHasTheMovedScrew) {
  // g d g⁻¹ is d seen in other coordinates: its axis is g(axis of d), same angle and slide
  test::RandomGeometry rnd(61);
  for (int i = 0; i < 1000; ++i) {
    const RigidTransform g = rnd.transform(5), d = rnd.transform(5);
    const FiniteScrew s = FiniteScrew::from_transform(d), c = FiniteScrew::from_transform(g * d * g.inverse());
    if (s.angle > M_PI - 1e-6) continue;  // at a half turn the axis sign is a convention, not moved by g
    ASSERT_NEAR(c.angle, s.angle, 1e-12);
    ASSERT_NEAR(c.translation, s.translation, 1e-11);
    const Line moved = g.apply(s.axis_line());
    ASSERT_LE((c.axis - moved.direction).norm(), 1e-11);
    ASSERT_LE((c.axis_line().moment - moved.moment).norm(), 1e-10);
  }
}

TEST(RigidTransform, CheckedMatrixNamesTheField) {
  Mat4 m = Mat4::Identity();
  m(0, 1) = 1e-3;
  EXPECT_THROW(RigidTransform::from_matrix_checked(m), InputError);
  try {
    RigidTransform::from_matrix_checked(m);
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "m");  // the argument; the command line names its JSON path
  }
  m(0, 1) = 1e-9;  // within the tolerance: accepted and projected onto a rotation
  const RigidTransform t = RigidTransform::from_matrix_checked(m);
  EXPECT_LE((t.rotation.transpose() * t.rotation - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(t.rotation.determinant(), 1.0, 1e-15);
}

}  // namespace
}  // namespace screwmesh::geom
