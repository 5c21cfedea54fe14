// A point against its targets (src/app/calibrate/calibrate_targets.h): the summary's numbers by dotted path, the seed
// statistics, each kind of target met within its tolerance widened by the seed spread, the miss in its scale, and
// the loss.
#include "app/calibrate/calibrate_targets.h"

#include <gtest/gtest.h>

#include <cmath>

namespace debrisbox {
namespace {

CalibrationTarget target(TargetKind kind, double value, double tolerance, double scale) {
  CalibrationTarget t;
  t.name = "t";
  t.kind = kind;
  t.value = value;
  t.tolerance = tolerance;
  t.scale = scale;
  return t;
}

TargetResult at(double mean, double spread) {
  TargetResult r;
  r.mean = mean;
  r.spread = spread;
  r.runs = 2;
  return r;
}

TEST(CalibrateTargets, SummaryNumbersAreFoundByKeysAndArrayIndices) {
  const nlohmann::json s = nlohmann::json::parse(R"({"a": {"b": 2.5, "ok": true, "list": [{"x": 1}, {"x": 7}]}})");
  EXPECT_EQ(summary_number(s, "a.b"), 2.5);
  EXPECT_EQ(summary_number(s, "a.ok"), 1.0);
  EXPECT_EQ(summary_number(s, "a.list.1.x"), 7.0);
  EXPECT_TRUE(std::isnan(summary_number(s, "a.list.2.x")));
  EXPECT_TRUE(std::isnan(summary_number(s, "a.c")));
  EXPECT_TRUE(std::isnan(summary_number(s, "a")));  // an object is not a number
}

TEST(CalibrateTargets, SeedStatisticsAreTheMeanAndTheSampleSpread) {
  const TargetResult r = seed_statistics({1.0, 2.0, 3.0, std::nan("")});
  EXPECT_EQ(r.runs, 3u);
  EXPECT_DOUBLE_EQ(r.mean, 2.0);
  EXPECT_DOUBLE_EQ(r.spread, 1.0);
  EXPECT_EQ(seed_statistics({4.0}).spread, 0.0);
  EXPECT_TRUE(std::isnan(seed_statistics({std::nan("")}).mean));
}

TEST(CalibrateTargets, EachKindIsMetWithinItsToleranceWidenedByTheSpread) {
  const CalibrationTarget value = target(TargetKind::value, 10.0, 1.0, 1.0);
  EXPECT_TRUE(judge(value, at(11.4, 0.5), nullptr).met);  // 1.4 <= 1 + 0.5
  const TargetResult off = judge(value, at(12.0, 0.5), nullptr);
  EXPECT_FALSE(off.met);
  EXPECT_DOUBLE_EQ(off.miss, 0.5);  // 2 - 1.5, in a scale of 1
  const CalibrationTarget below = target(TargetKind::below, 0.5, 0.0, 0.25);
  EXPECT_TRUE(judge(below, at(0.6, 0.2), nullptr).met);
  const TargetResult high = judge(below, at(1.0, 0.0), nullptr);
  EXPECT_FALSE(high.met);
  EXPECT_DOUBLE_EQ(high.miss, 2.0);  // 0.5 over, in a scale of 0.25
  const CalibrationTarget negative = target(TargetKind::below, 0.0, 0.0, 1.0);
  EXPECT_TRUE(judge(negative, at(-0.1, 0.0), nullptr).met);
  EXPECT_FALSE(judge(negative, at(0.1, 0.0), nullptr).met);
  const CalibrationTarget above = target(TargetKind::above, 3.0, 0.5, 1.0);
  EXPECT_TRUE(judge(above, at(2.6, 0.0), nullptr).met);
  EXPECT_DOUBLE_EQ(judge(above, at(2.0, 0.0), nullptr).miss, 0.5);
  CalibrationTarget less = target(TargetKind::less_than, 0.0, 0.0, 1.0);
  less.other = "o";
  const TargetResult other = at(5.0, 0.5);
  EXPECT_TRUE(judge(less, at(5.5, 0.5), &other).met);  // within the two spreads
  EXPECT_FALSE(judge(less, at(7.0, 0.5), &other).met);
  const TargetResult missing = judge(value, at(std::nan(""), std::nan("")), nullptr);
  EXPECT_FALSE(missing.met);
  EXPECT_TRUE(std::isnan(missing.miss));
}

TEST(CalibrateTargets, TheLossIsTheSumOfTheSquaredMisses) {
  TargetResult a, b;
  a.miss = 2.0;
  b.miss = 0.0;
  b.met = true;
  EXPECT_DOUBLE_EQ(point_loss({a, b}), 4.0);
  EXPECT_EQ(targets_met({a, b}), 1u);
  a.miss = std::nan("");
  EXPECT_TRUE(std::isnan(point_loss({a, b})));
}

}  // namespace
}  // namespace debrisbox
