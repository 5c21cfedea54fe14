// Head ranks, passes and the radius-by-rank regression (src/analysis/segregation.h).
#include "analysis/segregation.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

TEST(Segregation, ReversedOrderPassesAndRadiusClasses) {
  ParticleState initial, final;
  for (int i = 0; i < 10; ++i) {
    add(initial, i, 0, 0.105 + 0.01 * i);
    add(final, 9 - i, 0, 0.105 + 0.01 * i);
  }
  const std::vector<int> r0 = head_ranks(initial, {1, 0});
  const std::vector<int> r1 = head_ranks(final, {1, 0});
  const std::vector<int> moved = passes(initial, final, {1, 0});
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(r0[i], 10 - i);
    EXPECT_EQ(r1[i], i + 1);
    // Count overtakes pair by pair, as the paper defines passes.
    int overtakes = 0;
    for (int j = 0; j < 10; ++j) {
      const bool ahead0 = r0[j] < r0[i], ahead1 = r1[j] < r1[i];
      overtakes += (ahead0 && !ahead1) - (!ahead0 && ahead1 && j != i);
    }
    EXPECT_EQ(moved[i], overtakes);
    EXPECT_EQ(moved[i], 9 - 2 * i);
  }
  const std::vector<RadiusClassPasses> classes = passes_by_radius(initial, final, {1, 0}, 0.05);
  ASSERT_EQ(classes.size(), 2u);
  EXPECT_NEAR(classes[0].r_lo, 0.10, 1e-12);
  EXPECT_NEAR(classes[0].r_hi, 0.15, 1e-12);
  EXPECT_EQ(classes[0].count, 5);
  EXPECT_NEAR(classes[0].mean_passes, 5.0, 1e-12);   // 9 7 5 3 1: small ones went to the head
  EXPECT_NEAR(classes[1].mean_passes, -5.0, 1e-12);
  EXPECT_THROW(passes_by_radius(initial, final, {1, 0}, 0.0), std::invalid_argument);

  // A particle lost on the way drops out of both rankings, ties go to the lower id.
  final.alive[0] = 0;
  final.x[1] = final.x[2];
  const std::vector<int> lost = passes(initial, final, {1, 0});
  EXPECT_EQ(lost[0], 0);
  EXPECT_EQ(head_ranks(final, {1, 0})[1], 1);
  EXPECT_EQ(head_ranks(final, {1, 0})[2], 2);
  EXPECT_EQ(lost[1], (9 - 1) - 0);
}

TEST(Segregation, HeadRadiiRegression) {
  ParticleState s;
  // Rank k (x = 200 - k) has radius 0.3 - 0.001 k: exactly linear, larger nearer the head.
  for (int k = 150; k >= 1; --k) add(s, 200 - k, 0, 0.3 - 0.001 * k);
  add(s, 500, 0, 5.0, {}, true);  // fixed: no rank
  const HeadRadii h = head_radii(s, {1, 0});
  ASSERT_EQ(h.rank.size(), 100u);
  EXPECT_EQ(h.rank.front(), 1);
  EXPECT_EQ(h.rank.back(), 100);
  EXPECT_NEAR(h.radius.front(), 0.299, 1e-12);
  EXPECT_NEAR(h.slope, -0.001, 1e-12);
  EXPECT_NEAR(h.intercept, 0.3, 1e-12);
  EXPECT_NEAR(h.mean_radius, 0.3 - 0.001 * 50.5, 1e-12);

  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (std::size_t i = 0; i < s.size(); ++i) s.radius[i] += jitter(rng);
  EXPECT_LT(head_radii(s, {1, 0}, 100).slope, 0.0);
  EXPECT_EQ(head_radii(s, {1, 0}, 1).slope, 0.0);
  EXPECT_THROW(head_radii(s, {1, 0}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
