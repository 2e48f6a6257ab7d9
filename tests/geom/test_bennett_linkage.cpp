// The Bennett linkage (Perez Gracia ch. 2, §4.5-4.6): loop closure, the unique assembly, the
// tetrahedron in Modified Yu's coordinates, the Tsai-Roth linkage (docs/conventions.md) and the cylindroid of
// the coupler's displacement screws.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "random_geometry.h"
#include "screwmesh/geom/bennett_linkage.h"
#include "screwmesh/geom/bennett_tetrahedron.h"
#include "screwmesh/geom/common_normal.h"
#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/two_screw_cylindroid.h"

namespace screwmesh::geom {
using screwmesh::core::InputError;
namespace {

// A random valid linkage: b from Bennett's condition, b/a within [0.05, 20].
BennettLinkage random_linkage(test::RandomGeometry& rnd) {
  for (;;) {
    const double a = std::pow(10.0, rnd.uniform(-1, 1));
    const double alpha = rnd.uniform(-M_PI, M_PI), beta = rnd.uniform(-M_PI, M_PI);
    const double b = a * std::sin(beta) / std::sin(alpha);
    if (b < 0.05 * a || b > 20 * a || std::abs(std::sin(0.5 * (beta - alpha))) < 1e-3) continue;
    return BennettLinkage::from_parameters(a, alpha, b, beta, rnd.transform(5 * a));
  }
}

// Tsai-Roth, docs/conventions.md "Verified numbers": Modified Yu parameters of the first dyad.
const BennettTetrahedron kTsaiRoth{-1.22013487, 0.9271547678, 0.6453985162, 3.4129310408};

double line_gap(const Line& p, const Line& q) {  // sense ignored
  const auto d = [&](const Line& r) { return std::max((p.direction - r.direction).norm(), (p.moment - r.moment).norm()); };
  return std::min(d(q), d(q.reversed()));
}

TEST(BennettLinkage, LoopClosesOnRandomLinkagesAndAngles) {
  test::RandomGeometry rnd(61);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const BennettLinkage l = random_linkage(rnd);
    const BennettPose p = l.at(rnd.uniform(-M_PI, M_PI));
    worst = std::max(worst, p.loop_residual);
    ASSERT_LE(p.loop_residual, 1e-12) << i;
    ASSERT_NEAR(std::tan(0.5 * p.joint_angles[0]) * std::tan(0.5 * p.joint_angles[1]), l.angle_ratio(),
                1e-9 * (1 + std::abs(l.angle_ratio())));
    // consecutive axes are a, b, a, b apart along their common normals, which meet at the feet
    const std::array<double, 4> len = {l.a, l.b, l.a, l.b};
    for (int k = 0; k < 4; ++k) {
      const CommonNormal n = common_normal(p.axes[k], p.axes[(k + 1) % 4]);
      ASSERT_NEAR(std::abs(n.angle.du), len[k], 1e-11 * l.a);
      ASSERT_LE((n.foot_a - p.feet[k]).norm(), 1e-9 * l.a);
    }
  }
  RecordProperty("worst_loop_residual", std::to_string(worst));
}

TEST(BennettLinkage, InputAngleZeroAndHalfTurn) {
  const BennettLinkage l = BennettLinkage::from_parameters(1.0, 0.4, std::sin(1.1) / std::sin(0.4), 1.1);
  for (double t : {0.0, M_PI, -M_PI, 1e-9, M_PI - 1e-9}) EXPECT_LE(l.at(t).loop_residual, 1e-14) << t;
}

TEST(BennettLinkage, OneAssemblyPerInputAngle) {
  // Holding θ1, J2 is fixed and J3 turns with θ2 about it; J4 is fixed with the ground. The angle
  // condition J3·J4 = cos α has two roots in θ2; only the angle relation's root closes the loop.
  test::RandomGeometry rnd(67);
  for (int i = 0; i < 50; ++i) {
    const BennettLinkage l = random_linkage(rnd);
    const double t1 = rnd.uniform(-3, 3);
    const BennettPose p = l.at(t1);
    const Line j4 = p.axes[3];
    const auto j3 = [&](double t2) {
      const RigidTransform f = p.frames[1] * RigidTransform{
          Eigen::AngleAxisd(t2, Vec3::UnitZ()).toRotationMatrix() * Eigen::AngleAxisd(l.beta, Vec3::UnitX()).toRotationMatrix(),
          Eigen::AngleAxisd(t2, Vec3::UnitZ()).toRotationMatrix() * Vec3(l.b, 0, 0)};
      return Line{f.rotation.col(2), f.translation.cross(f.rotation.col(2))};
    };
    const auto g = [&](double t2) { return j3(t2).direction.dot(j4.direction) - std::cos(l.alpha); };
    int roots = 0, closing = 0;
    const int n = 4000;
    for (int k = 0; k < n; ++k) {
      double lo = -M_PI + 2 * M_PI * k / n, hi = lo + 2 * M_PI / n;
      if ((g(lo) > 0) == (g(hi) > 0)) continue;
      for (int it = 0; it < 60; ++it) ((g(lo) > 0) == (g(0.5 * (lo + hi)) > 0) ? lo : hi) = 0.5 * (lo + hi);
      ++roots;
      const CommonNormal cn = common_normal(j3(lo), j4);
      if (std::abs(std::abs(cn.angle.du) - l.a) < 1e-6 * l.a) {
        ++closing;
        EXPECT_NEAR(std::remainder(lo - p.joint_angles[1], 2 * M_PI), 0.0, 1e-9);
      }
    }
    EXPECT_EQ(roots, 2) << i;
    EXPECT_EQ(closing, 1) << i;
  }
}

TEST(BennettLinkage, RefusesWhatIsNotABennettLinkage) {
  const double a = 1.0, alpha = 0.5, beta = 1.2, b = a * std::sin(beta) / std::sin(alpha);
  EXPECT_NO_THROW(BennettLinkage::from_parameters(a, alpha, b, beta));
  EXPECT_NO_THROW(BennettLinkage::from_parameters(a, alpha, b * (1 + 1e-10), beta));
  EXPECT_THROW(BennettLinkage::from_parameters(a, alpha, b * (1 + 1e-6), beta), InputError);
  EXPECT_THROW(BennettLinkage::from_parameters(a, alpha, b, -beta), InputError);
  EXPECT_THROW(BennettLinkage::from_parameters(0.0, alpha, b, beta), InputError);
  EXPECT_THROW(BennettLinkage::from_parameters(a, 0.0, b, 0.0), InputError);      // planar
  EXPECT_THROW(BennettLinkage::from_parameters(a, alpha, a, alpha), InputError);  // folded
  EXPECT_THROW(BennettLinkage::from_parameters(a, NAN, b, beta), InputError);
  try {
    BennettLinkage::from_parameters(a, alpha, 2 * b, beta, RigidTransform::identity(), 1e-9);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "b");  // the argument that breaks eq. (2.2)
    EXPECT_NE(std::string(e.what()).find("Bennett's condition"), std::string::npos);
  }
  // nearly planar (twists 1e-6) is still a Bennett linkage and closes
  const BennettLinkage flat = BennettLinkage::from_parameters(1.0, 1e-6, std::sin(3e-6) / std::sin(1e-6), 3e-6);
  EXPECT_LE(flat.at(0.7).loop_residual, 1e-12);
}

TEST(BennettLinkage, DyadsRoundTrip) {
  test::RandomGeometry rnd(71);
  for (int i = 0; i < 500; ++i) {
    const BennettLinkage l = random_linkage(rnd);
    const double t = rnd.uniform(-3, 3);
    const BennettPose p = l.at(t);
    // the senses of V and H need not be given consistently
    const Line v = i % 2 ? p.axes[2].reversed() : p.axes[2], h = i % 3 ? p.axes[3] : p.axes[3].reversed();
    const BennettLinkage m = BennettLinkage::from_dyads(p.axes[0], p.axes[1], h, v);
    ASSERT_NEAR(m.a, l.a, 1e-10 * l.a);
    ASSERT_NEAR(m.b, l.b, 1e-10 * l.a);
    const BennettPose q = m.at(m.reference_angle);
    for (int k = 0; k < 4; ++k) ASSERT_LE(line_gap(q.axes[k], p.axes[k]), 1e-9 * (1 + l.a)) << i << " " << k;
    // and the rebuilt linkage moves like the original: same coupler displacement
    const RigidTransform d1 = l.at(t + 0.5).coupler * p.coupler.inverse();
    const RigidTransform d2 = m.at(m.reference_angle + 0.5).coupler * q.coupler.inverse();
    ASSERT_LE((d1.rotation - d2.rotation).norm(), 1e-9);
    ASSERT_LE((d1.translation - d2.translation).norm(), 1e-9 * (1 + l.a + l.base.translation.norm()));
  }
}

TEST(BennettLinkage, DyadsThatAreNotBennettAreRefused) {
  const BennettPose p = BennettLinkage::from_parameters(1.0, 0.5, std::sin(1.2) / std::sin(0.5), 1.2).at(0.8);
  const RigidTransform nudge{Eigen::AngleAxisd(1e-4, Vec3::UnitY()).toRotationMatrix(), Vec3(0, 0, 0)};
  EXPECT_THROW(BennettLinkage::from_dyads(p.axes[0], p.axes[1], p.axes[3], nudge.apply(p.axes[2])), InputError);
  EXPECT_THROW(BennettLinkage::from_dyads(p.axes[0], p.axes[1], p.axes[3], p.axes[0]), InputError);
  const Line shifted{p.axes[2].direction, p.axes[2].moment + p.axes[2].direction.cross(Vec3(0, 0, 1e-3))};
  EXPECT_THROW(BennettLinkage::from_dyads(p.axes[0], p.axes[1], p.axes[3], shifted), InputError);
}

TEST(BennettTetrahedron, TsaiRothAxesAndLinkage) {
  // G_numer and W_numer of Perez Gracia ch. 5 (principal frame), to their printed digits
  const Line g = kTsaiRoth.fixed_axis(), w = kTsaiRoth.moving_axis();
  EXPECT_LE((g.direction - Vec3(.8838278702, -.1206493541, .4519867580)).norm(), 3e-9);
  EXPECT_LE((g.moment - Vec3(-.5853506912, -.3598007854, 1.048569486)).norm(), 3e-9);
  EXPECT_LE((w.direction - Vec3(.9246409849, .1262206607, .3593151722)).norm(), 3e-9);
  EXPECT_LE((w.moment - Vec3(-.3708108723, .3434393781, .8335795652)).norm(), 3e-9);
  const BennettLinkage l = BennettLinkage::from_tetrahedron(kTsaiRoth);
  EXPECT_NEAR(l.a, 0.7649541536, 1e-9);               // r
  EXPECT_NEAR(std::abs(l.alpha), 0.2676285290, 1e-9);  // ρ
  EXPECT_NEAR(l.b, 2.2236487496, 1e-9);               // p
  EXPECT_NEAR(std::abs(l.beta), 0.8768324025, 1e-9);   // ξ
  EXPECT_NEAR(std::sin(l.alpha) / l.a, 0.345700632, 1e-9);
  EXPECT_NEAR(std::sin(l.beta) / l.b, 0.345700632, 1e-9);
  double worst = 0.0;  // a full cycle
  for (int k = 0; k < 360; ++k) worst = std::max(worst, l.at(l.reference_angle + k * M_PI / 180).loop_residual);
  EXPECT_LE(worst, 1e-14);
  // docs/conventions.md: the second dyad is the first under the half turn about Z, fixed and moving exchanged
  const BennettTetrahedron s = kTsaiRoth.second_dyad();
  const RigidTransform rz{Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero()};
  EXPECT_LE(line_gap(s.fixed_axis(), rz.apply(w)), 1e-12);
  EXPECT_LE(line_gap(s.moving_axis(), rz.apply(g)), 1e-12);
}

TEST(BennettTetrahedron, SecondExampleDyadsOfTheErrata) {
  // docs/conventions.md, misprint 8 (δ = 60°, d = 2.5 reading): G, W in the principal frame; H, V = Rz(π) W, Rz(π) G
  const Line g = Line::from_plucker({0.9467972934, 0.3162573988, -0.0596334039}, {-0.2994539521, 0.8691460099, -0.145025011});
  const Line w = Line::from_plucker({0.9414755847, -0.3144797958, -0.1213514788}, {-0.3303638747, -0.8751477804, -0.295119822});
  const RigidTransform rz{Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero()};
  const BennettLinkage l = BennettLinkage::from_dyads(g, w, rz.apply(w), rz.apply(g), 1e-8);
  EXPECT_NEAR(l.a, 1.845951180, 2e-9);
  EXPECT_NEAR(std::abs(l.alpha), 0.644888867, 2e-9);
  EXPECT_NEAR(l.b, 1.903605856, 2e-9);
  EXPECT_NEAR(std::abs(l.beta), 0.668595009, 2e-9);
  // the dyads carry 10 printed digits, so eq. (2.2) holds to ~1e-10 and the loop closes to that
  EXPECT_LE(l.at(l.reference_angle + 1.0).loop_residual, 1e-9);
  // and these dyads sit in Modified Yu's position: the tetrahedron rebuilds them
  double residual = 1.0;
  BennettTetrahedron::from_dyad(g, w, &residual);
  EXPECT_LE(residual, 1e-8);
}

TEST(BennettTetrahedron, YuCoordinatesRoundTrip) {
  test::RandomGeometry rnd(73);
  for (int i = 0; i < 1000; ++i) {
    const BennettTetrahedron t{rnd.uniform(-3, 3), rnd.uniform(-3, 3), rnd.uniform(-3, 3), rnd.uniform(0.01, 2 * M_PI - 0.01)};
    if (std::abs(t.a) < 0.05 || std::abs(t.b) < 0.05 || std::abs(t.c) < 0.05 || std::abs(t.a - t.b) < 0.05) continue;
    double residual = 1.0;
    const BennettTetrahedron back = BennettTetrahedron::from_dyad(t.fixed_axis(), t.moving_axis(), &residual);
    ASSERT_LE(residual, 1e-12);
    ASSERT_NEAR(back.a, t.a, 1e-12);
    ASSERT_NEAR(back.b, t.b, 1e-12);
    ASSERT_NEAR(back.c, t.c, 1e-12);
    ASSERT_NEAR(back.kappa, t.kappa, 1e-12);
    // the joint axes pass through the vertices: A on G, B on W, C on V, D on H
    const auto x = t.vertices();
    const BennettTetrahedron s = t.second_dyad();
    ASSERT_LE(t.fixed_axis().distance_to(x[0]), 1e-12);
    ASSERT_LE(t.moving_axis().distance_to(x[1]), 1e-12);
    ASSERT_LE(s.moving_axis().distance_to(x[2]), 1e-12);
    ASSERT_LE(s.fixed_axis().distance_to(x[3]), 1e-12);
    // the four lines are a Bennett linkage whose joint feet are the vertices
    const RigidTransform place = rnd.transform(3);
    const BennettLinkage l = BennettLinkage::from_tetrahedron(t, place);
    const BennettPose p = l.at(l.reference_angle);
    for (int k = 0; k < 4; ++k) ASSERT_LE((p.feet[k] - place.apply_point(x[k])).norm(), 1e-10) << i;
    // Yu's frame: the origin at the midpoint of the main diagonal A C
    ASSERT_LE((t.yu_frame().apply_point(Vec3::Zero()) - 0.5 * (x[0] + x[2])).norm(), 1e-15);
  }
}

Eigen::Matrix<double, 6, 1> six(const DualVector& s) {
  Eigen::Matrix<double, 6, 1> v;
  v << s.re, s.du;
  return v;
}

TEST(BennettLinkage, CouplerScrewsLieOnOneCylindroid) {
  // Huang: the displacement screws of the coupler (magnitude tan(θ/2), Parkin's pitch) are a 2-system,
  // and its cylindroid is centred on the tetrahedron with the nodal line along Modified Yu's Z.
  test::RandomGeometry rnd(79);
  for (int i = 0; i < 200; ++i) {
    BennettTetrahedron t{rnd.uniform(0.2, 2), rnd.uniform(-2, -0.2), rnd.uniform(0.2, 2), rnd.uniform(0.3, 2 * M_PI - 0.3)};
    if (i == 0) t = kTsaiRoth;
    const RigidTransform place = rnd.transform(2);
    const BennettLinkage l = BennettLinkage::from_tetrahedron(t, place);
    const RigidTransform c1 = l.at(l.reference_angle).coupler;
    std::vector<Screw> screws;
    std::vector<Eigen::Matrix<double, 6, 1>> cols;
    for (int k = 1; k < 40; ++k) {
      const FiniteScrew s = FiniteScrew::from_transform(l.at(l.reference_angle + k * 2 * M_PI / 40).coupler * c1.inverse());
      ASSERT_EQ(s.kind, ScrewKind::screw);
      if (s.angle > 3.0) continue;  // tan(θ/2) → ∞ at the half turn
      cols.push_back(six(s.rodrigues_screw()));
      screws.push_back({s.axis_line(), s.parkin_pitch()});
    }
    ASSERT_GE(cols.size(), 10u);
    Eigen::MatrixXd m(6, cols.size());
    for (std::size_t k = 0; k < cols.size(); ++k) m.col(k) = cols[k];
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
    ASSERT_LE(svd.singularValues()(2) / svd.singularValues()(0), 1e-12) << i;
    const auto cyl = TwoScrewCylindroid::from_screws(screws[1], screws[screws.size() / 2]);
    for (const Screw& s : screws) {
      const Vec3 sa = cyl.screw_a.axis.direction, z = cyl.nodal_direction();
      const double theta = std::atan2(sa.cross(s.axis.direction).dot(z), sa.dot(s.axis.direction));
      const Screw g = cyl.generator(theta);
      ASSERT_LE(line_gap(g.axis, s.axis), 1e-9) << i;
      ASSERT_NEAR(g.pitch, s.pitch, 1e-9) << i;
    }
    const Line yu_z = place.apply(Line{Vec3::UnitZ(), Vec3::Zero()});
    ASSERT_LE(line_gap(cyl.nodal_line(), yu_z), 1e-9) << i;
    ASSERT_LE((cyl.centre() - place.translation).norm(), 1e-9) << i;
  }
}

}  // namespace
}  // namespace screwmesh::geom
