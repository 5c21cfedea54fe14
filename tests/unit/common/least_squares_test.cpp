// Weighted linear least squares (src/common/least_squares.h) against answers worked out by hand. Exact
// data are recovered to within a few rounding errors of the decomposition: 1e-13 for numbers of order 1.
#include "common/least_squares.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace debrisbox {
namespace {

constexpr double kRounding = 1e-13;

const BasisFunction kOne = [](double) { return 1.0; };
const BasisFunction kX = [](double x) { return x; };
const BasisFunction kX2 = [](double x) { return x * x; };

TEST(LeastSquares, AKnownLineIsRecoveredWithRSquaredOne) {
  const std::array<BasisFunction, 2> basis{kOne, kX};
  const std::vector<double> x{1, 2, 3, 4, 5}, y{1.5, 1.0, 0.5, 0.0, -0.5};  // y = 2 - 0.5 x
  const LeastSquaresFit fit = fit_least_squares(basis, x, y);
  ASSERT_EQ(fit.coefficients.size(), 2u);
  EXPECT_NEAR(fit.coefficients[0], 2.0, kRounding);
  EXPECT_NEAR(fit.coefficients[1], -0.5, kRounding);
  EXPECT_NEAR(fit.r_squared, 1.0, kRounding);
  EXPECT_NEAR(fit.residual_sum_of_squares, 0.0, kRounding);
  EXPECT_EQ(fit.points, 5u);
  EXPECT_EQ(fit.rank, 2u);
  EXPECT_EQ(fit.weight_sum, 5.0);
  EXPECT_NEAR(evaluate(fit, basis, 10.0), -3.0, kRounding);
}

TEST(LeastSquares, KnownCoefficientsOfAQuadraticAreRecovered) {
  const std::array<BasisFunction, 3> basis{kOne, kX, kX2};
  std::vector<double> x, y;
  for (double v = -2.0; v <= 3.0; v += 0.5) {
    x.push_back(v);
    y.push_back(1.0 - 2.0 * v + 0.5 * v * v);
  }
  const LeastSquaresFit fit = fit_least_squares(basis, x, y);
  EXPECT_NEAR(fit.coefficients[0], 1.0, kRounding);
  EXPECT_NEAR(fit.coefficients[1], -2.0, kRounding);
  EXPECT_NEAR(fit.coefficients[2], 0.5, kRounding);
  EXPECT_NEAR(fit.r_squared, 1.0, kRounding);
}

TEST(LeastSquares, AShapeThroughTheOriginIsScaled) {
  // One basis function, no constant term: y = 1.5 sin x.
  const std::array<BasisFunction, 1> basis{[](double x) { return std::sin(x); }};
  std::vector<double> x, y;
  for (int k = 0; k < 7; ++k) {
    x.push_back(0.3 * k);
    y.push_back(1.5 * std::sin(0.3 * k));
  }
  EXPECT_NEAR(fit_least_squares(basis, x, y).coefficients[0], 1.5, kRounding);
}

TEST(LeastSquares, RSquaredOfConstructedResiduals) {
  const std::array<BasisFunction, 2> line{kOne, kX};
  const std::vector<double> x{-1, 0, 1};
  // y = x + (1, -2, 1): the residual is orthogonal to 1 and x, so the line is y = x; S = 6, and about the
  // mean 0 the total is 0 + 4 + 4 = 8: R^2 = 1 - 6/8.
  const LeastSquaresFit quarter = fit_least_squares(line, x, std::vector<double>{0, -2, 2});
  EXPECT_NEAR(quarter.coefficients[0], 0.0, kRounding);
  EXPECT_NEAR(quarter.coefficients[1], 1.0, kRounding);
  EXPECT_NEAR(quarter.residual_sum_of_squares, 6.0, kRounding);
  EXPECT_NEAR(quarter.r_squared, 0.25, kRounding);
  // A symmetric bump: the best line is the mean, which explains nothing.
  EXPECT_NEAR(fit_least_squares(line, x, std::vector<double>{0, 3, 0}).r_squared, 0.0, kRounding);
  // Without a constant term the model can be worse than the mean: y = (2, 3, 4) against c x gives c = 1,
  // residuals 3, 3, 3: S = 27 against a total of 2, R^2 = 1 - 27/2.
  const std::array<BasisFunction, 1> slope_only{kX};
  const LeastSquaresFit worse = fit_least_squares(slope_only, x, std::vector<double>{2, 3, 4});
  EXPECT_NEAR(worse.coefficients[0], 1.0, kRounding);
  EXPECT_NEAR(worse.r_squared, -12.5, kRounding);
  // Nothing to explain: NaN, not a number that looks like a verdict.
  EXPECT_TRUE(std::isnan(fit_least_squares(line, x, std::vector<double>{4, 4, 4}).r_squared));
}

TEST(LeastSquares, WeightsCountAsRepeatedPoints) {
  const std::array<BasisFunction, 2> line{kOne, kX};
  // By hand, weights (1, 2, 1): weighted means x 1, y 1.25; Sxx = 2, Sxy = 1.25 - 0.25 = 1, slope 0.5,
  // intercept 0.75; residuals -0.75, 0.75, -0.75: S = 0.5625 * 4 = 2.25 against a total of
  // 1.5625 + 2 * 0.5625 + 0.0625 = 2.75, R^2 = 2/11.
  const std::vector<double> x{0, 1, 2}, y{0, 2, 1}, w{1, 2, 1};
  const LeastSquaresFit fit = fit_least_squares(line, x, y, w);
  EXPECT_NEAR(fit.coefficients[0], 0.75, kRounding);
  EXPECT_NEAR(fit.coefficients[1], 0.5, kRounding);
  EXPECT_NEAR(fit.residual_sum_of_squares, 2.25, kRounding);
  EXPECT_NEAR(fit.r_squared, 2.0 / 11.0, kRounding);
  EXPECT_EQ(fit.weight_sum, 4.0);
  const LeastSquaresFit repeated =
      fit_least_squares(line, std::vector<double>{0, 1, 1, 2}, std::vector<double>{0, 2, 2, 1});
  EXPECT_NEAR(repeated.coefficients[0], fit.coefficients[0], kRounding);
  EXPECT_NEAR(repeated.coefficients[1], fit.coefficients[1], kRounding);
  EXPECT_NEAR(repeated.r_squared, fit.r_squared, kRounding);
}

TEST(LeastSquares, ZeroWeightsAndNonFiniteValuesLeaveAPointOut) {
  const std::array<BasisFunction, 2> line{kOne, kX};
  const std::vector<double> x{1, 2, 3, NAN, 4, 5}, y{1.5, 1.0, 0.5, 7.0, 9.0, INFINITY};
  const std::vector<double> w{1, 1, 1, 1, 0, 1};
  const LeastSquaresFit fit = fit_least_squares(line, x, y, w);
  EXPECT_EQ(fit.points, 3u);
  EXPECT_NEAR(fit.coefficients[0], 2.0, kRounding);
  EXPECT_NEAR(fit.coefficients[1], -0.5, kRounding);
  // A basis function that is not finite at a point leaves it out too.
  const std::array<BasisFunction, 1> inverse{[](double v) { return 1.0 / v; }};
  EXPECT_EQ(fit_least_squares(inverse, std::vector<double>{0, 1, 2}, std::vector<double>{5, 2, 1}).points, 2u);
}

TEST(LeastSquares, ARankDeficientBasisGivesTheMinimumNormSolution) {
  // x and 2x fit y = 5x by any c1 + 2 c2 = 5; the least norm is (1, 2).
  const std::array<BasisFunction, 2> twice{kX, [](double x) { return 2.0 * x; }};
  const LeastSquaresFit fit = fit_least_squares(twice, std::vector<double>{1, 2, 3}, std::vector<double>{5, 10, 15});
  EXPECT_EQ(fit.rank, 1u);
  EXPECT_NEAR(fit.coefficients[0], 1.0, kRounding);
  EXPECT_NEAR(fit.coefficients[1], 2.0, kRounding);
  EXPECT_NEAR(fit.r_squared, 1.0, kRounding);
}

TEST(LeastSquares, NoPointGivesNaN) {
  const std::array<BasisFunction, 2> line{kOne, kX};
  const LeastSquaresFit none = fit_least_squares(line, std::vector<double>{}, std::vector<double>{});
  EXPECT_EQ(none.points, 0u);
  ASSERT_EQ(none.coefficients.size(), 2u);
  EXPECT_TRUE(std::isnan(none.coefficients[0]) && std::isnan(none.coefficients[1]));
  EXPECT_TRUE(std::isnan(none.r_squared) && std::isnan(none.residual_sum_of_squares));
}

TEST(LeastSquares, InputsAreChecked) {
  const std::array<BasisFunction, 1> one{kOne};
  const std::vector<double> two{1, 2};
  EXPECT_THROW(fit_least_squares(std::span<const BasisFunction>{}, two, two), std::invalid_argument);
  EXPECT_THROW(fit_least_squares(one, two, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(fit_least_squares(one, two, two, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(fit_least_squares(one, two, two, std::vector<double>{1, -1}), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
