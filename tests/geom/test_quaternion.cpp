// Quaternions (QUADD, QUSMULT, QUMULT, QUCONJ, QUNORM, QUANGLE, QUINV) and rotation matrices.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/quaternion.h"

namespace screwmesh::geom {
namespace {

double distance(const Quaternion& a, const Quaternion& b) { return std::abs(a.w - b.w) + (a.v - b.v).norm(); }

Quaternion random_quaternion(test::RandomGeometry& rnd, double scale) {
  return {rnd.uniform(-scale, scale), rnd.vec(scale)};
}

TEST(Quaternion, ProductIsRotationMatrixProduct) {
  test::RandomGeometry rnd(10);
  for (int i = 0; i < 10000; ++i) {
    const Mat3 ra = rnd.rotation(), rb = rnd.rotation();
    const Quaternion qa = Quaternion::from_rotation_matrix(ra), qb = Quaternion::from_rotation_matrix(rb);
    ASSERT_LE(((qa * qb).rotation_matrix() - ra * rb).cwiseAbs().maxCoeff(), 1e-14);
    const Vec3 x = rnd.vec(3);
    ASSERT_LE(((qa * qb).rotate(x) - qa.rotate(qb.rotate(x))).norm(), 1e-14);
    ASSERT_LE((qa.rotate(x) - ra * x).norm(), 1e-14);
  }
}

TEST(Quaternion, FromRotationMatrixRoundTrip) {
  test::RandomGeometry rnd(11);
  for (int i = 0; i < 10000; ++i) {
    const Mat3 r = rnd.rotation();
    const Quaternion q = Quaternion::from_rotation_matrix(r);
    ASSERT_GE(q.w, 0.0);
    ASSERT_NEAR(q.norm(), 1.0, 1e-15);
    ASSERT_LE((q.rotation_matrix() - r).cwiseAbs().maxCoeff(), 1e-15 * 4);
    // the unnormalized Shepperd quaternion is a positive multiple of it
    const Quaternion s = Quaternion::scaled_from_rotation_matrix(r);
    ASSERT_GT(s.norm(), 0.9);
    ASSERT_LE(distance(s.normalized(), q), 1e-15);
  }
  // every pivot of Shepperd's method: half turns about the axes and near them
  for (const Vec3& n : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1e-9, 0).normalized()}) {
    const Quaternion q = Quaternion::from_axis_angle(n, M_PI);
    const Quaternion back = Quaternion::from_rotation_matrix(q.rotation_matrix());
    EXPECT_LE((back.rotation_matrix() - q.rotation_matrix()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(std::abs(back.v.dot(n)), 1.0, 1e-15);
  }
}

TEST(Quaternion, InverseConjugateAndNorm) {
  test::RandomGeometry rnd(12);
  for (int i = 0; i < 1000; ++i) {
    const Quaternion a = random_quaternion(rnd, 3), b = random_quaternion(rnd, 3);
    ASSERT_LE(distance(a * a.inverse(), Quaternion::identity()), 1e-14);             // QUINV
    ASSERT_LE(distance(a.inverse() * a, Quaternion::identity()), 1e-14);
    ASSERT_NEAR((a * a.conjugate()).w, a.squared_norm(), 1e-13);                      // QUCONJ, QUNORM
    ASSERT_LE((a * a.conjugate()).v.norm(), 1e-13);
    ASSERT_NEAR((a * b).norm(), a.norm() * b.norm(), 1e-13 * a.norm() * b.norm());    // N_PQ = N_P N_Q
    ASSERT_LE(distance((a * b).conjugate(), b.conjugate() * a.conjugate()), 1e-13);
    ASSERT_LE(distance((a * b).inverse(), b.inverse() * a.inverse()), 1e-13);
  }
}

TEST(Quaternion, AdditionAndScalingDistribute) {
  test::RandomGeometry rnd(13);
  for (int i = 0; i < 1000; ++i) {
    const Quaternion a = random_quaternion(rnd, 2), b = random_quaternion(rnd, 2), c = random_quaternion(rnd, 2);
    const double k = rnd.uniform(-3, 3);
    ASSERT_LE(distance((a + b) * c, a * c + b * c), 1e-13);  // QUADD
    ASSERT_LE(distance((k * a) * b, k * (a * b)), 1e-13);     // QUSMULT
    ASSERT_LE(distance(a + b, b + a), 0.0);
  }
}

TEST(Quaternion, AngleOfAxisAngle) {
  test::RandomGeometry rnd(14);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 n = rnd.unit();
    const double angle = rnd.uniform(0, 2 * M_PI);
    const Quaternion q = Quaternion::from_axis_angle(n, angle);
    ASSERT_NEAR(q.angle(), angle, 1e-14);
    // QUANGLE: arccos(a / √N_Q), for any scale of the quaternion
    const double k = rnd.uniform(0.1, 10);
    ASSERT_NEAR((k * q).polar_angle(), std::acos(q.w), 1e-7);
    ASSERT_NEAR((k * q).polar_angle(), 0.5 * angle, 1e-14);
    ASSERT_LE((q.rotation_matrix() - Eigen::AngleAxisd(angle, n).toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-15 * 4);
  }
  EXPECT_EQ(Quaternion::identity().angle(), 0.0);
  EXPECT_NEAR(Quaternion::from_axis_angle({0, 0, 1}, M_PI).angle(), M_PI, 1e-15);
}

}  // namespace
}  // namespace screwmesh::geom
