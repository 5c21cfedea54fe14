// The search of `debrisbox calibrate` (src/app/calibrate/calibrate_search.h): the Halton start's known points, the
// likelihood weights' effective number of points, and the rounds' draws: in the unit cube, the same for the same
// seed and round, concentrated around the points that did best.
#include "app/calibrate/calibrate_search.h"

#include <gtest/gtest.h>

#include <cmath>

namespace debrisbox {
namespace {

TEST(CalibrateSearch, HaltonPointsAreTheRadicalInversesInBasesTwoAndThree) {
  const std::vector<UnitPoint> p = halton_points(4, 2);
  ASSERT_EQ(p.size(), 4u);
  const double expected[4][2] = {{0.5, 1.0 / 3}, {0.25, 2.0 / 3}, {0.75, 1.0 / 9}, {0.125, 4.0 / 9}};
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(p[k][0], expected[k][0]) << k;
    EXPECT_DOUBLE_EQ(p[k][1], expected[k][1]) << k;
  }
}

TEST(CalibrateSearch, WeightsKeepAThirdOfThePointsEffectiveAndNoneForAFailedPoint) {
  std::vector<double> losses;
  for (int k = 0; k < 30; ++k) losses.push_back(k * k);
  losses.push_back(std::nan(""));
  const std::vector<double> w = likelihood_weights(losses);
  double sum = 0.0;
  for (double x : w) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(w.back(), 0.0);
  EXPECT_NEAR(effective_points(w), 10.0, 0.01);  // a third of the 30 valid points
  for (std::size_t k = 1; k < 30; ++k) EXPECT_LT(w[k], w[k - 1]) << "the lower loss weighs more";
  const std::vector<double> equal = likelihood_weights({2.0, 2.0, 2.0, 2.0});
  for (double x : equal) EXPECT_DOUBLE_EQ(x, 0.25);
  for (double x : likelihood_weights({std::nan(""), std::nan("")})) EXPECT_EQ(x, 0.0);
}

TEST(CalibrateSearch, ARoundIsInTheCubeTheSameForItsSeedAndGathersNearTheBestPoints) {
  // 40 points on a line, the loss lowest at u = 0.3: the round's points lie closer to it than the start's.
  std::vector<UnitPoint> points;
  std::vector<double> losses;
  for (int k = 0; k < 40; ++k) {
    const double u = (k + 0.5) / 40.0;
    points.push_back({u, 1.0 - u});
    losses.push_back(100.0 * (u - 0.3) * (u - 0.3));
  }
  const std::vector<double> w = likelihood_weights(losses);
  const std::vector<UnitPoint> a = draw_round(points, w, 200, 7, 2), b = draw_round(points, w, 200, 7, 2);
  const std::vector<UnitPoint> other = draw_round(points, w, 200, 7, 3);
  ASSERT_EQ(a.size(), 200u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, other);
  double before = 0.0, after = 0.0;
  for (const UnitPoint& p : points) before += std::abs(p[0] - 0.3) / points.size();
  for (const UnitPoint& p : a) {
    for (double u : p) {
      EXPECT_GE(u, 0.0);
      EXPECT_LE(u, 1.0);
    }
    after += std::abs(p[0] - 0.3) / a.size();
  }
  EXPECT_LT(after, 0.5 * before);
  // Without a weight (every point failed) the round is drawn uniformly.
  const std::vector<UnitPoint> uniform = draw_round(points, std::vector<double>(40, 0.0), 400, 7, 1);
  double mean = 0.0;
  for (const UnitPoint& p : uniform) mean += p[0] / uniform.size();
  EXPECT_NEAR(mean, 0.5, 0.05);
}

}  // namespace
}  // namespace debrisbox
