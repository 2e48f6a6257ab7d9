// A sweep's one task (pipeline/sweep.h): the shard a task id falls in, the seeded random tasks,
// and what each --what learns of a task, on the default sample's task.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "screwmesh/core/error.h"
#include "screwmesh/geom/line.h"
#include "screwmesh/geom/rr_synthesis.h"
#include "screwmesh/pipeline/sweep.h"

namespace screwmesh::pipeline {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Tsai and Roth's task (Perez Gracia §5.3.1), samples/default.json's.
RelativeScrewsTask tsai_roth() {
  auto row = [](const geom::Vec3& d, const geom::Vec3& p, double deg, double t) {
    return geom::FiniteScrew::from_axis(geom::Line::from_point_direction(p, d), deg * kDeg, t);
  };
  return {row({0, 0, 1}, {0, 0, 0}, 40, 0.8), row({std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}, {0, 1, 0}, 70, 0.6)};
}

TEST(SweepShard, EveryIdFallsInExactlyOneShardAndTheSharesAreEven) {
  std::array<int, 4> count{};
  for (int i = 0; i < 4000; ++i) {
    int shards = 0;
    for (int k = 1; k <= 4; ++k)
      if (in_shard("s1-" + std::to_string(i), {k, 4})) ++shards, ++count[k - 1];
    ASSERT_EQ(shards, 1) << i;
  }
  for (int c : count) EXPECT_NEAR(c, 1000, 100);
  for (int i = 0; i < 50; ++i) EXPECT_TRUE(in_shard(std::to_string(i), {1, 1}));
}

TEST(SweepShard, IsFnv1aOfTheIdModuloTheCount) {
  // FNV-1a 64 of "a" is 0xaf63dc4c8601ec8c (the published test vector): 641996 modulo 10⁶.
  EXPECT_TRUE(in_shard("a", {641997, 1000000}));
  EXPECT_FALSE(in_shard("a", {641996, 1000000}));
  EXPECT_TRUE(in_shard("a", {1, 4}));  // ≡ 0 (mod 4)
}

TEST(RandomSweepTask, IsTheSameForTheSameSeedAndIndexAndKeepsToItsRanges) {
  for (std::uint64_t i = 0; i < 200; ++i) {
    const RandomSweepTask t = random_sweep_task(7, i), again = random_sweep_task(7, i);
    EXPECT_EQ(t.task.s13.axis, again.task.s13.axis);
    EXPECT_EQ(t.angle13_deg, again.angle13_deg);
    EXPECT_NE(t.angle12_deg, random_sweep_task(8, i).angle12_deg);
    for (const double a : {t.angle12_deg, t.angle13_deg}) EXPECT_TRUE(a >= 20 && a <= 160) << a;
    EXPECT_NEAR(t.task.s12.angle, t.angle12_deg * kDeg, 1e-12);
    EXPECT_NEAR((t.task.s12.axis - geom::Vec3::UnitZ()).norm(), 0.0, 1e-15);
    EXPECT_NEAR(t.task.s12.point.norm(), 0.0, 1e-15);
    const double tilt = std::acos(t.task.s13.axis.z()) / kDeg;
    EXPECT_TRUE(tilt >= 20 - 1e-9 && tilt <= 70 + 1e-9) << tilt;
    for (const double s : {t.task.s12.translation, t.task.s13.translation}) EXPECT_TRUE(s >= 0.2 && s <= 1.0) << s;
    // The 0.2-1.5 distance is of a point in z = 0; the axis' foot is no farther.
    EXPECT_LE(t.task.s13.point.norm(), 1.5 + 1e-9);
    // Rounded to 1e-6: the task file's text is short.
    EXPECT_EQ(std::round(t.angle12_deg * 1e6) / 1e6, t.angle12_deg);
  }
}

TEST(RandomSweepTask, TheFirstTwoHundredOfSeedSevenAllSynthesize) {
  for (std::uint64_t i = 0; i < 200; ++i) {
    const RandomSweepTask t = random_sweep_task(7, i);
    EXPECT_NO_THROW(geom::synthesize_rr(t.task.s12, t.task.s13)) << i;
  }
}

TEST(SweepTask, SynthLearnsTheLinkageOnly) {
  const SweepOutcome o = sweep_task(tsai_roth(), {}, SweepWhat::synth);
  EXPECT_FALSE(o.assembly);
  EXPECT_FALSE(o.print);
  EXPECT_NEAR(o.synthesis.relative_screws[0].angle / kDeg, 40.0, 1e-9);
  EXPECT_LT(o.synthesis.relative_residual, 1e-12);
}

TEST(SweepTask, DesignAndPrintOfTheDefaultTaskAreTheSampleTablesNumbers) {
  ModelOptions options;
  options.solids = {Solid::links, Solid::cylindroid};  // replaced by the sweep's own
  const SweepOutcome d = sweep_task(tsai_roth(), options, SweepWhat::design);
  ASSERT_TRUE(d.assembly);
  EXPECT_TRUE(d.assembly->full_turn);
  EXPECT_NEAR(d.assembly->min_clearance_mm, 0.80, 0.005);  // README: 0.80 mm
  EXPECT_FALSE(d.print);
  const SweepOutcome p = sweep_task(tsai_roth(), options, SweepWhat::print);
  ASSERT_TRUE(p.print);
  EXPECT_EQ(p.print->analysis.verdict, mesh::PrintVerdict::fused);  // README: refused, 55.4 mm² would fuse
  EXPECT_NE(p.print->refusal.find("would fuse"), std::string::npos) << p.print->refusal;
  EXPECT_EQ(p.assembly->min_clearance_mm, d.assembly->min_clearance_mm);
}

TEST(SweepTask, ATaskOfNoLinkageIsRefusedNamingTheTask) {
  RelativeScrewsTask t = tsai_roth();
  t.s13 = geom::FiniteScrew::from_axis(geom::Line::from_point_direction({0, 1, 0}, {0, 0, 1}), 70 * kDeg, 0.6);
  try {
    sweep_task(t, {}, SweepWhat::design);
    FAIL() << "parallel S12 and S13 accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path.rfind("task", 0), 0u) << e.field_path;
  }
}

TEST(SweepWhat, NamesRoundTripAndUnknownOnesAreNone) {
  for (SweepWhat w : {SweepWhat::synth, SweepWhat::design, SweepWhat::print})
    EXPECT_EQ(find_sweep_what(sweep_what_name(w)), w);
  EXPECT_FALSE(find_sweep_what("kit"));
  EXPECT_TRUE(sweep_solids(SweepWhat::synth).empty());
}

}  // namespace
}  // namespace screwmesh::pipeline
