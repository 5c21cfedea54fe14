#include "common/line_fit.h"

#include <array>
#include <stdexcept>

#include "common/least_squares.h"

namespace debrisbox {

LineFit fit_line(std::span<const double> x, std::span<const double> y, std::span<const double> weights) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
  if (!weights.empty() && weights.size() != x.size()) throw std::invalid_argument("fit_line: weights and x differ in length");
  // The weighted means over the pairs that fit_least_squares will use, to centre x on.
  double sum_w = 0.0, sum_wx = 0.0, sum_wy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (w < 0.0) throw std::invalid_argument("fit_line: a weight is negative");
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(w) || !(w > 0.0)) continue;
    sum_w += w;
    sum_wx += w * x[i];
    sum_wy += w * y[i];
  }
  LineFit line;
  if (!(sum_w > 0.0)) return line;
  line.mean_x = sum_wx / sum_w;
  line.mean_y = sum_wy / sum_w;
  const double centre = line.mean_x;
  const std::array<BasisFunction, 2> basis{[](double) { return 1.0; }, [centre](double v) { return v - centre; }};
  const LeastSquaresFit fit = fit_least_squares(basis, x, y, weights);
  line.points = fit.points;
  line.slope = fit.coefficients[1];
  line.intercept = fit.coefficients[0] - line.slope * centre;
  line.r_squared = fit.r_squared;
  return line;
}

}  // namespace debrisbox
