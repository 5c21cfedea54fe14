// The arithmetic of `debrisbox verify` (src/app/verify/verify_stats.h): spreads, errors in units of a spread, the
// chaos excess and the criterion, against hand-computed values.
#include "app/verify/verify_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace debrisbox {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(VerifyStats, SpreadIsTheSampleStandardDeviationOfTheFiniteValues) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, squares sum 32, n - 1 = 7.
  EXPECT_DOUBLE_EQ(sample_spread({2, 4, 4, 4, 5, 5, 7, 9}), std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(sample_spread({2, kNaN, 4, 4, 4, 5, 5, 7, kInf, 9}), std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(finite_mean({2, kNaN, 4}), 3.0);
  EXPECT_EQ(finite_count({2, kNaN, 4, kInf}), 2u);
  EXPECT_TRUE(std::isnan(sample_spread({3.0})));
  EXPECT_TRUE(std::isnan(sample_spread({3.0, kNaN})));
  EXPECT_TRUE(std::isnan(finite_mean({})));
  EXPECT_EQ(sample_spread({1.5, 1.5}), 0.0);
  EXPECT_EQ(finite_median({3, 1, kNaN, 2}), 2.0);
  EXPECT_EQ(finite_median({4, 1, 3, 2}), 2.5);
}

TEST(VerifyStats, NormalisedErrorIsTheDeviationInSpreads) {
  EXPECT_DOUBLE_EQ(normalised_error(12.0, 10.0, 4.0), 0.5);
  EXPECT_DOUBLE_EQ(normalised_error(8.0, 10.0, 4.0), 0.5);
  EXPECT_EQ(normalised_error(10.0, 10.0, 4.0), 0.0);
  EXPECT_EQ(normalised_error(10.0, 10.0, 0.0), 0.0) << "no deviation is no error, whatever the spread";
  EXPECT_EQ(normalised_error(10.5, 10.0, 0.0), kInf);
  EXPECT_TRUE(std::isnan(normalised_error(kNaN, 10.0, 1.0)));
  EXPECT_TRUE(std::isnan(normalised_error(10.0, 10.0, kNaN)));
  EXPECT_TRUE(std::isnan(normalised_error(1.0, 10.0, -1.0)));
}

TEST(VerifyStats, ChaosExcessCountsWhatIsBeyondAThirdOfTheSeedSpreadInPerturbationSpreads) {
  // seed spread 3: a third is 1; |13 - 10| - 1 = 2 beyond it, in perturbation spreads of 0.5: 4.
  EXPECT_DOUBLE_EQ(chaos_excess(13.0, 10.0, 3.0, 0.5), 4.0);
  EXPECT_EQ(chaos_excess(10.9, 10.0, 3.0, 0.5), 0.0) << "within a third of the seed spread";
  EXPECT_EQ(chaos_excess(10.9, 10.0, 3.0, 0.0), 0.0);
  EXPECT_EQ(chaos_excess(13.0, 10.0, 3.0, 0.0), kInf) << "chaos does not move it, the variant does";
  EXPECT_TRUE(std::isnan(chaos_excess(13.0, 10.0, kNaN, 0.5)));
  EXPECT_TRUE(std::isnan(chaos_excess(13.0, 10.0, 3.0, kNaN)));
}

TEST(VerifyStats, LargestRanksNotANumberFirst) {
  const Largest l = largest({0.1, 0.7, 0.3});
  EXPECT_EQ(l.value, 0.7);
  EXPECT_EQ(l.index, 1u);
  EXPECT_EQ(largest({0.1, kInf, 0.3}).index, 1u);
  const Largest n = largest({0.1, kNaN, 9.0});
  EXPECT_TRUE(std::isnan(n.value));
  EXPECT_EQ(n.index, 1u);
  EXPECT_EQ(largest({}).index, 0u);
}

TEST(VerifyStats, TheStrictRuleIsEveryErrorWithinAThird) {
  EXPECT_TRUE(strictly_within({0.0, 0.2, 1.0 / 3.0}));
  EXPECT_FALSE(strictly_within({0.0, 0.34}));
  EXPECT_FALSE(strictly_within({0.0, kNaN}));
  EXPECT_FALSE(strictly_within({kInf}));
  EXPECT_TRUE(strictly_within({}));
}

TEST(VerifyStats, TheCriterionIsNoMoreExcessThanTheWorstPerturbedRun) {
  EXPECT_TRUE(within({0.0, 1.5, 2.0}, 2.0));
  EXPECT_FALSE(within({0.0, 2.01}, 2.0));
  EXPECT_FALSE(within({0.0, kNaN}, 2.0)) << "an error that cannot be computed never passes";
  EXPECT_FALSE(within({0.0, kInf}, 2.0));
  EXPECT_TRUE(within({0.0, 0.0}, 0.0)) << "within a third of the seed spread passes when chaos moves nothing";
  EXPECT_FALSE(within({0.0}, kNaN));
}

}  // namespace
}  // namespace debrisbox
