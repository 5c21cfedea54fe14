// The least-squares line y = intercept + slope x through points (the head's radius against rank,
// analysis/segregation.h; the plotted regression lines of runs without a summary; the slopes and orders of
// the analytic cases): the two-function case of common/least_squares.h.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>

namespace debrisbox {

struct LineFit {
  double slope = NAN;      // NaN without a point; 0 when the x of the points are all equal (or one point)
  double intercept = NAN;  // NaN without a point; the mean of y when the slope is 0
  double mean_x = NAN;     // of the points used (weighted, when weights are given)
  double mean_y = NAN;
  double r_squared = NAN;  // as LeastSquaresFit's: NaN without a point or when y does not vary
  std::size_t points = 0;  // pairs with a finite x, y (and weight > 0) (the others are left out)
};

// Fits the pairs (x[i], y[i]) with both finite, each with weights[i] (all 1 when empty); std::invalid_argument
// when the sizes differ or a weight is negative. The basis is {1, x - mean x}, centred on the mean: ranks run
// to ~100 and radii are ~0.1 m, so an uncentred x would cost digits for no reason, and with all x equal
// the second function is zero at every point, which the minimum-norm solution turns into slope 0 exactly.
LineFit fit_line(std::span<const double> x, std::span<const double> y, std::span<const double> weights = {});

}  // namespace debrisbox
