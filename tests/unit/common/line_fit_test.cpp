// The least-squares line (src/common/line_fit.h), the two-function case of common/least_squares.h. Its
// coefficients come from an orthogonal decomposition, so exact data are recovered to within a few
// rounding errors (1e-13 here), not bit for bit as the hand-written sums did.
#include "common/line_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace debrisbox {
namespace {

constexpr double kRounding = 1e-13;

TEST(LineFit, AnExactLineIsFoundExactly) {
  // y = 2 - 0.5 x: mean x 3, mean y 0.5, Sxx = 10, Sxy = -5, all exact in binary.
  const std::vector<double> x{1, 2, 3, 4, 5};
  const std::vector<double> y{1.5, 1.0, 0.5, 0.0, -0.5};
  const LineFit fit = fit_line(x, y);
  EXPECT_NEAR(fit.slope, -0.5, kRounding);
  EXPECT_NEAR(fit.intercept, 2.0, kRounding);
  EXPECT_EQ(fit.mean_x, 3.0);
  EXPECT_EQ(fit.mean_y, 0.5);
  EXPECT_NEAR(fit.r_squared, 1.0, kRounding);
  EXPECT_EQ(fit.points, 5u);
}

TEST(LineFit, ANoisySetMatchesTheHandComputedLine) {
  // By hand: mean x = 3, mean y = 30.1 / 5 = 6.02; deviations of x -2..2, of y -3.92, -2.12, 0.18, 1.78,
  // 4.08; Sxx = 10, Sxy = 7.84 + 2.12 + 0 + 1.78 + 8.16 = 19.9; slope 1.99, intercept 6.02 - 3 * 1.99 = 0.05.
  const std::vector<double> x{1, 2, 3, 4, 5};
  const std::vector<double> y{2.1, 3.9, 6.2, 7.8, 10.1};
  const LineFit fit = fit_line(x, y);
  EXPECT_NEAR(fit.slope, 1.99, 1e-12);
  EXPECT_NEAR(fit.intercept, 0.05, 1e-12);
  EXPECT_NEAR(fit.mean_y, 6.02, 1e-12);
  // Syy = 3.92^2 + 2.12^2 + 0.18^2 + 1.78^2 + 4.08^2 = 39.708; R^2 = Sxy^2 / (Sxx Syy) = 396.01 / 397.08.
  EXPECT_NEAR(fit.r_squared, 396.01 / 397.08, 1e-12);
}

TEST(LineFit, WeightedPointsMatchTheHandComputedLine) {
  // Weights (1, 2, 1), worked in least_squares_test.cpp: slope 0.5, intercept 0.75, R^2 = 2/11; the
  // weighted means are x 1, y 1.25.
  const std::vector<double> x{0, 1, 2}, y{0, 2, 1}, w{1, 2, 1};
  const LineFit fit = fit_line(x, y, w);
  EXPECT_NEAR(fit.slope, 0.5, kRounding);
  EXPECT_NEAR(fit.intercept, 0.75, kRounding);
  EXPECT_EQ(fit.mean_x, 1.0);
  EXPECT_EQ(fit.mean_y, 1.25);
  EXPECT_NEAR(fit.r_squared, 2.0 / 11.0, kRounding);
  EXPECT_THROW(fit_line(x, y, std::vector<double>{1, 1}), std::invalid_argument);
  EXPECT_THROW(fit_line(x, y, std::vector<double>{1, -1, 1}), std::invalid_argument);
}

TEST(LineFit, DegenerateXGivesAFlatLineThroughTheMean) {
  const std::vector<double> x{2, 2, 2};
  const std::vector<double> y{1, 2, 6};
  const LineFit fit = fit_line(x, y);
  EXPECT_EQ(fit.slope, 0.0);
  EXPECT_NEAR(fit.intercept, 3.0, kRounding);
  const LineFit one = fit_line(std::vector<double>{7}, std::vector<double>{0.25});
  EXPECT_EQ(one.slope, 0.0);
  EXPECT_NEAR(one.intercept, 0.25, kRounding);
  EXPECT_EQ(one.points, 1u);
}

TEST(LineFit, PairsWithANonFiniteValueAreLeftOut) {
  const std::vector<double> x{1, 2, NAN, 3, 4};
  const std::vector<double> y{1.5, 1.0, 9.0, 0.5, INFINITY};
  const LineFit fit = fit_line(x, y);
  EXPECT_EQ(fit.points, 3u);
  EXPECT_NEAR(fit.slope, -0.5, kRounding);
  EXPECT_NEAR(fit.intercept, 2.0, kRounding);
}

TEST(LineFit, NoPointsGiveNoLine) {
  const LineFit none = fit_line(std::vector<double>{}, std::vector<double>{});
  EXPECT_TRUE(std::isnan(none.slope) && std::isnan(none.intercept));
  EXPECT_EQ(none.points, 0u);
  const LineFit all_nan = fit_line(std::vector<double>{NAN}, std::vector<double>{1.0});
  EXPECT_TRUE(std::isnan(all_nan.slope) && std::isnan(all_nan.intercept));
}

TEST(LineFit, SizesMustAgree) {
  EXPECT_THROW(fit_line(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
