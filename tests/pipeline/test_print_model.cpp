// The print stage: every part on the bed on a face, the print posed free of collisions and
// turned for the least support, the clearance coupon, and what is refused.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>

#include "screwmesh/core/error.h"
#include "screwmesh/geom/line.h"
#include "screwmesh/mesh/clearance_coupon.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "screwmesh/pipeline/build_model.h"

namespace screwmesh::pipeline {
namespace {

using geom::Vec3;

// Tsai and Roth's task (Perez Gracia §5.3.1), the default sample's, as two screws from the origin
// about z and through (0, 1, 0) about (sin 30°, 0, cos 30°).
RelativeScrewsTask tsai_roth_task() {
  const auto screw = [](const Vec3& at, const Vec3& dir, double deg, double t) {
    return geom::FiniteScrew::from_axis(geom::Line::from_point_direction(at, dir), deg * M_PI / 180, t);
  };
  return {screw({0, 0, 0}, {0, 0, 1}, 40, 0.8), screw({0, 1, 0}, {0.5, 0, std::sqrt(0.75)}, 70, 0.6)};
}

ModelOptions with_solids(std::vector<Solid> solids) {
  ModelOptions o;
  o.solids = std::move(solids);
  o.chordal_error_mm = 0.2;
  return o;
}

struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
};
Box box_of(const core::TriangleMesh& m) {
  Box b;
  for (const auto& v : m.vertices) b.lo = b.lo.cwiseMin(v), b.hi = b.hi.cwiseMax(v);
  return b;
}

// The area of the triangles lying on the bed, z = 0.
double area_on_bed(const core::TriangleMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &p = m.vertices[t[0]], &q = m.vertices[t[1]], &r = m.vertices[t[2]];
    if (std::abs(p.z()) < 1e-9 && std::abs(q.z()) < 1e-9 && std::abs(r.z()) < 1e-9) a += 0.5 * (q - p).cross(r - p).norm();
  }
  return a;
}

TEST(PrintModel, EveryPartLiesOnTheBedOnAFaceSideBySide) {
  const Model m = build_model(tsai_roth_task(), with_solids({Solid::tetrahedron, Solid::links, Solid::clearance_coupon}));
  ASSERT_EQ(m.parts.size(), 6u);
  EXPECT_EQ(m.parts[5].name, "clearance-coupon");
  double previous_end = -std::numeric_limits<double>::infinity();
  for (const core::Part& p : m.parts) {
    const Box b = box_of(p.mesh);
    EXPECT_EQ(b.lo.z(), 0.0) << p.name;
    EXPECT_GT(area_on_bed(p.mesh), 1.0) << p.name;  // a face on the bed, not a vertex or an edge
    EXPECT_NEAR(b.lo.y() + b.hi.y(), 0.0, 1e-9) << p.name;
    EXPECT_GE(b.lo.x(), previous_end + 10.0 - 1e-9) << p.name;
    previous_end = b.hi.x();
  }
  // The tetrahedron on a face: three of its corners on the bed.
  int on_bed = 0;
  for (const auto& v : m.parts[0].mesh.vertices) on_bed += std::abs(v.z()) < 1e-9;
  EXPECT_EQ(on_bed, 3);
}

// The round pins in round holes of these links, laid out as the print would be, have the
// bores' crowns and the pins' undersides within two layers of their mates: the printability
// analysis finds it, and no print is written (the issue measured 55 mm² under 0.4 mm in all).
TEST(PrintModel, APrintThatWouldFuseIsAnalysedAndNotWritten) {
  const Model m = build_model(tsai_roth_task(), with_solids({Solid::links, Solid::print}));
  for (const core::Part& p : m.parts) EXPECT_NE(p.name, "print");
  ASSERT_TRUE(m.report.print);
  const PrintReport& r = *m.report.print;
  EXPECT_EQ(r.analysis.verdict, mesh::PrintVerdict::fused);
  ASSERT_EQ(r.analysis.parts.size(), 4u);
  double fused = 0;
  for (const mesh::PartPrintability& p : r.analysis.parts) {
    EXPECT_GT(p.fused_mm2, 1.0) << "every link has a joint surface laid on its mate";
    fused += p.fused_mm2;
  }
  // At these tests' coarse tessellation (0.2 mm chordal error) 33 mm²; the issue measured 55 on
  // the default's 0.05 mm files, which the analysis gives too (55.3).
  EXPECT_GT(fused, 25.0);
  EXPECT_LT(fused, 70.0);
  EXPECT_NEAR(r.analysis.min_gap_mm, 0.3, 1e-6) << "the joints' own gaps";
  EXPECT_NE(r.refusal.find("link-1 faces down within 0.4 mm above another link"), std::string::npos) << r.refusal;
}

TEST(PrintModel, AssemblyStaysInTheWorldFrame) {
  const Model m = build_model(tsai_roth_task(), with_solids({Solid::links, Solid::assembly}));
  ASSERT_EQ(m.assembly.size(), 4u);
  ASSERT_TRUE(m.motion && m.report.assembly);
  // The assembled links are where the motion puts them at the assembly's angle, vertex for vertex,
  // not laid out: the assembly's lowest point is not pinned to z = 0.
  const auto& keys = m.motion->theta_deg;
  const std::size_t k = std::size_t(std::find(keys.begin(), keys.end(), m.report.assembly->input_angle_deg) - keys.begin());
  ASSERT_LT(k, keys.size());
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const core::TriangleMesh& a = m.assembly[std::size_t(i)].mesh;
    const core::TriangleMesh& link = m.motion->links[std::size_t(i)].mesh;
    ASSERT_EQ(a.vertices.size(), link.vertices.size());
    for (std::size_t v = 0; v < a.vertices.size(); ++v)
      ASSERT_LT((a.vertices[v] - m.motion->poses[k][std::size_t(i)].apply_point(link.vertices[v])).norm(), 1e-9);
    lowest = std::min(lowest, box_of(a).lo.z());
  }
  EXPECT_NE(lowest, 0.0);
}

TEST(PrintModel, CouponForEveryTaskPrintForSynthesisOnly) {
  const LineDisplacementTask line{{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Model m = build_model(line, with_solids({Solid::clearance_coupon}));
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].name, "clearance-coupon");
  EXPECT_TRUE(mesh::check_mesh(m.parts[0].mesh).valid);
  try {
    build_model(line, with_solids({Solid::print}));
    ADD_FAILURE() << "print of a cylindroid task accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, "solids");
  }
}

// The coupon's joints have the links' axial gap: its volume is that of the coupon built with
// axial_gap = axial_clearance_mm (laid on the bed, which moves it rigidly), not the default's.
TEST(PrintModel, CouponJointsHaveTheLinksAxialGap) {
  const LineDisplacementTask line{{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  ModelOptions o = with_solids({Solid::clearance_coupon});
  o.axial_clearance_mm = 0.5;
  const double volume = mesh::check_mesh(build_model(line, o).parts.at(0).mesh).volume;
  mesh::ClearanceCouponOptions c;
  c.chordal_error = o.chordal_error_mm;
  c.axial_gap = 0.5;
  EXPECT_NEAR(volume, mesh::check_mesh(mesh::clearance_coupon(c).mesh).volume, 1e-6 * volume);
  c.axial_gap = 0;
  EXPECT_GT(std::abs(volume - mesh::check_mesh(mesh::clearance_coupon(c).mesh).volume), 1e-3 * volume);
}

}  // namespace
}  // namespace screwmesh::pipeline
