// Issue 3, "Agreement": the finite screw cylindroid with Parkin's pitch (Ramahi-Tokad) and the
// cylindroid of two screws (Perez Gracia ch. 3) spanned by its basis screws ℘α=0, ℘α=π are one
// surface with one pitch distribution, generator by generator.
#include <gtest/gtest.h>

#include "random_geometry.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/geom/two_screw_cylindroid.h"

namespace screwmesh::geom {
namespace {

TEST(CylindroidAgreement, FiniteScrewCylindroidIsTheTwoScrewCylindroidOfItsBasis) {
  test::RandomGeometry rnd(2718);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const double scale = std::pow(10.0, rnd.uniform(-1, 2));
    const FiniteScrewCylindroid f(rnd.unit(), rnd.vec(scale), rnd.unit(), rnd.vec(scale));
    if (f.cos_beta() < 1e-3) continue;  // a flat pencil of half turns: all pitches 0, no cylindroid
    const Screw a = f.basis_alpha_0(), b = f.basis_alpha_pi();
    const TwoScrewCylindroid t = TwoScrewCylindroid::from_screws(a, b);
    const double tol = 1e-10 * scale / f.sin_beta();
    ASSERT_NEAR(t.pitch_max, f.pitch_max(), tol) << i;
    ASSERT_NEAR(t.pitch_min, f.pitch_min(), tol) << i;
    ASSERT_LE((t.centre() - f.centre()).norm(), tol) << i;
    ASSERT_NEAR(std::abs(t.nodal_direction().dot(f.nodal_line().direction)), 1.0, 1e-12) << i;
    const Vec3 x = f.sticher_to_world().rotation.col(0), z = f.sticher_to_world().rotation.col(2);
    for (double al = -M_PI; al <= M_PI; al += 0.3) {
      const Line g = f.generator(al);
      // t's orientation angle is measured from s_A = x about unit(s_A × s_B) = −y: θ = φ.
      const Screw s = t.generator(std::atan2(g.direction.dot(z), g.direction.dot(x)));
      const double sign = s.axis.direction.dot(g.direction) < 0 ? -1.0 : 1.0;
      ASSERT_LE((sign * s.axis.direction - g.direction).norm(), 1e-12) << i << " " << al;
      ASSERT_LE((sign * s.axis.moment - g.moment).norm(), tol) << i << " " << al;
      ASSERT_NEAR(s.pitch, f.parkin_pitch(al), tol) << i << " " << al;
      ASSERT_LE(std::abs(t.canonical_residual(f.surface_point(al, rnd.uniform(-3, 3)))), tol * scale * scale) << i;
    }
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

}  // namespace
}  // namespace screwmesh::geom
