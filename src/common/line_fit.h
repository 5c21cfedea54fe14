// The least-squares line y = intercept + slope x through points, the one fit of debrisbox (the head's
// radius against rank, analysis/segregation.h, and the plotted regression lines of runs without a summary).
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>

namespace debrisbox {

struct LineFit {
  double slope = NAN;      // NaN without a point; 0 when the x of the points are all equal (or one point)
  double intercept = NAN;  // NaN without a point; the mean of y when the slope is 0
  double mean_x = NAN;     // of the points used
  double mean_y = NAN;
  std::size_t points = 0;  // pairs with a finite x and y (the others are left out)
};

// Fits the pairs (x[i], y[i]) with both finite (std::invalid_argument when the sizes differ). The sums
// run in index order and are centred on the means: ranks run to ~100 and radii are ~0.1 m, so the raw
// normal equations would lose digits to cancellation for no reason.
inline LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
  auto used = [&](std::size_t i) { return std::isfinite(x[i]) && std::isfinite(y[i]); };
  double sx = 0.0, sy = 0.0, n = 0.0;
  LineFit fit;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!used(i)) continue;
    sx += x[i];
    sy += y[i];
    n += 1.0;
    ++fit.points;
  }
  if (fit.points == 0) return fit;
  fit.mean_x = sx / n;
  fit.mean_y = sy / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!used(i)) continue;
    sxx += (x[i] - fit.mean_x) * (x[i] - fit.mean_x);
    sxy += (x[i] - fit.mean_x) * (y[i] - fit.mean_y);
  }
  fit.slope = sxx > 0.0 ? sxy / sxx : 0.0;
  fit.intercept = fit.mean_y - fit.slope * fit.mean_x;
  return fit;
}

}  // namespace debrisbox
