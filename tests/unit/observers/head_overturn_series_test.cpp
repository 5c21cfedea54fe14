// The head's overturning over a run (src/observers/head_overturn_series.h): a 2 x 2 block of disks rolling forward
// rigidly (rotation +1, du/dz = 1/s) while translating at 2 m/s, then at 0.5 m/s with a top disk laid down on
// the bed at the front: the rows of head_overturn.csv, the cumulative turnover, the means over the moving
// rows only, and the state a checkpoint carries.
#include "observers/head_overturn_series.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "unit/analysis/synthetic_states.h"
#include "unit/support/csv_rows.h"

namespace debrisbox {
namespace {

using test_support::csv_rows;

const Bed kBed(std::vector<Vec2d>{{-10, 0}, {10, 0}});
const Vec2d kAlong{1, 0};

// Disks of radius 0.5 at (0, 0.5), (1, 0.5), (0, 1.5), (1, 1.5): velocity (2, 0) plus a clockwise spin of
// 1 rad/s about the centroid (0.5, 1), the top moving forward.
ParticleState rolling_block() {
  ParticleState s;
  s.resize(4);
  s.x = {0, 1, 0, 1};
  s.y = {0.5, 0.5, 1.5, 1.5};
  for (std::size_t i = 0; i < 4; ++i) {
    s.radius[i] = 0.5;
    s.set_mass_properties(i, 2500);
    s.vx[i] = 2.0 + (s.y[i] - 1.0);
    s.vy[i] = -(s.x[i] - 0.5);
  }
  return s;
}

// The block slowed to a translation at 0.5 m/s, its top-left disk laid down on the bed ahead of it.
ParticleState slowed_with_one_laid_down() {
  ParticleState s = rolling_block();
  s.x[2] = 2.0;
  s.y[2] = 0.5;
  for (std::size_t i = 0; i < 4; ++i) {
    s.vx[i] = 0.5;
    s.vy[i] = 0.0;
  }
  return s;
}

TEST(HeadOverturnSeries, EachRowHasTheHeadsRotationShearAndCumulativeTurnover) {
  HeadOverturnSeries series(4);
  series.record(1.0, rolling_block(), kBed, kAlong);
  series.record(2.0, slowed_with_one_laid_down(), kBed, kAlong);
  const auto rows = csv_rows(series.csv());
  EXPECT_EQ(rows.header, "time_s,head_count,head_velocity_m_per_s,forward_rotation,shear_rate_per_s,laid_down,lifted,"
                         "through_down,through_up");
  ASSERT_EQ(rows.rows.size(), 2u);
  const auto& a = rows.rows[0];
  EXPECT_EQ(a[0], 1.0);
  EXPECT_EQ(a[1], 4.0);
  EXPECT_NEAR(a[2], 2.0, 1e-9);
  EXPECT_NEAR(a[3], 1.0, 1e-6) << "a rigid forward roll";
  EXPECT_NEAR(a[4], 1.0, 1e-6) << "u = 2 + (z - 1)";
  EXPECT_EQ(a[5], 0.0);
  const auto& b = rows.rows[1];
  EXPECT_NEAR(b[2], 0.5, 1e-9);
  EXPECT_EQ(b[3], 0.0) << "a translation does not turn";
  EXPECT_EQ(b[5], 1.0) << "the top disk laid down on the bed";
  EXPECT_EQ(b[6], 0.0);
}

TEST(HeadOverturnSeries, TheSummaryAveragesTheMovingRowsOnly) {
  HeadOverturnSeries series(4);
  series.record(1.0, rolling_block(), kBed, kAlong);
  series.record(2.0, slowed_with_one_laid_down(), kBed, kAlong);
  const nlohmann::json s = series.summary();
  EXPECT_EQ(s["head_count"], 4);
  EXPECT_EQ(s["moving_rows"], 1) << "the head at 0.5 m/s is settling, not flowing";
  EXPECT_NEAR(s["forward_rotation_mean"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(s["forward_rotation_row_fraction"], 1.0);
  EXPECT_NEAR(s["shear_rate_mean_per_s"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(s["laid_down"], 1);
  EXPECT_EQ(s["lifted"], 0);
  EXPECT_EQ(s["caterpillar_index"], 1.0);
  EXPECT_EQ(s["bed_layer_gap_m"], 0.5) << "the median radius";
}

TEST(HeadOverturnSeries, ARestoredSeriesCountsOnFromWhereItWas) {
  HeadOverturnSeries whole(4), first(4);
  for (HeadOverturnSeries* s : {&whole, &first}) s->record(1.0, rolling_block(), kBed, kAlong);
  BinaryWriter w;
  first.save(w);
  HeadOverturnSeries after(4);
  BinaryReader in(w.bytes(), "checkpoint");
  after.restore(in);
  EXPECT_TRUE(in.at_end());
  for (HeadOverturnSeries* s : {&whole, &after}) s->record(2.0, slowed_with_one_laid_down(), kBed, kAlong);
  EXPECT_EQ(after.csv(), whole.csv());
  EXPECT_EQ(after.summary(), whole.summary());
}

// Two layers of ten disks of radius 0.5 on the bed (analysis/head_overturn_test.cpp's).
ParticleState two_layers() {
  ParticleState s;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 10; ++i) analysis_fixtures::add(s, 0.5 + i, 0.5 + j, 0.5);
  }
  return s;
}

TEST(HeadOverturnSeries, ARestoredSeriesContinuesAsTheUninterruptedOne) {
  ParticleState s = two_layers();
  for (std::size_t i = 0; i < s.size(); ++i) s.vx[i] = 2.0 + s.y[i];
  HeadOverturnSeries run(100);
  run.record(0.0, s, analysis_fixtures::plain(), {1, 0});
  BinaryWriter saved;
  run.save(saved);
  HeadOverturnSeries resumed(100);
  BinaryReader in(saved.bytes(), "test");
  resumed.restore(in);
  EXPECT_TRUE(in.at_end());
  for (int i = 10; i < 20; ++i) {  // the top laid down ahead, as in ATopLaidDownAtTheFrontGivesShareOne
    s.x[i] += 10.0;
    s.y[i] = 0.5;
  }
  run.record(0.05, s, analysis_fixtures::plain(), {1, 0});
  resumed.record(0.05, s, analysis_fixtures::plain(), {1, 0});
  EXPECT_EQ(run.csv(), resumed.csv());
  EXPECT_EQ(run.summary(), resumed.summary());
  EXPECT_EQ(run.summary()["laid_down"], 10);
  EXPECT_EQ(run.summary()["caterpillar_index"], 1.0);
  EXPECT_EQ(run.summary()["through_index"], 0.0);
  EXPECT_EQ(run.summary()["moving_rows"], 2);
  EXPECT_NE(run.csv().find("0.050000,20,"), std::string::npos) << run.csv();
}

TEST(HeadOverturnSeries, CorruptZonesAreRefused) {
  BinaryWriter w;
  w.str("header\n");
  w.vec(std::vector<std::uint8_t>{0, 7});
  w.vec(std::vector<std::uint8_t>{0, 0});
  HeadOverturnSeries s(4);
  BinaryReader in(w.bytes(), "checkpoint");
  EXPECT_THROW(s.restore(in), std::runtime_error);
  BinaryWriter sizes;
  sizes.str("header\n");
  sizes.vec(std::vector<std::uint8_t>{0});
  sizes.vec(std::vector<std::uint8_t>{0, 0});
  BinaryReader in2(sizes.bytes(), "checkpoint");
  EXPECT_THROW(s.restore(in2), std::runtime_error);
}

}  // namespace
}  // namespace debrisbox
