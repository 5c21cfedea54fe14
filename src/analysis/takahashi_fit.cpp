#include "analysis/takahashi_fit.h"

#include <algorithm>
#include <array>
#include <functional>
#include <stdexcept>

#include "common/least_squares.h"

namespace debrisbox {

namespace {

// Depths scanned before the golden section: the layers' own spacing is the scale on which S(h) can turn,
// and profiles have at most a few tens of layers.
constexpr int kScanPoints = 64;
// The golden section stops when its bracket is this fraction of h_max: far below any depth that matters
// (10^-9 of a 10 m flow is a nanometre), and reached in ~40 steps from a scan interval.
constexpr double kDepthTolerance = 1e-9;

// The linear part: u_s for a fixed h, and the fit's weighted residual S(h).
LeastSquaresFit fit_at_depth(std::span<const double> z, std::span<const double> u, std::span<const double> w,
                             double h) {
  const std::array<BasisFunction, 1> basis{[h](double zz) { return takahashi_shape(zz / h); }};
  return fit_least_squares(basis, z, u, w);
}

using Objective = std::function<double(double)>;

// The least of `s` in [a, b] to within `tolerance`, by golden section (s taken to have one minimum there).
double golden_section(const Objective& s, double a, double b, double tolerance) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);  // 1 / golden ratio
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double sc = s(c), sd = s(d);
  while (b - a > tolerance) {
    if (sc < sd) {  // the minimum is in [a, d]: d becomes the bracket's end, c its new inner point
      b = d;
      d = c;
      sd = sc;
      c = b - ratio * (b - a);
      sc = s(c);
    } else {  // in [c, b]
      a = c;
      c = d;
      sc = sd;
      d = a + ratio * (b - a);
      sd = s(d);
    }
  }
  return 0.5 * (a + b);
}

// The h in [lo, hi] with the least S(h): the best of a scan, refined by golden section between its
// neighbours. The scan's best point and the bounds stay candidates: a best depth on a bound (common for
// real flows, see velocity_profile.h) is then found exactly rather than to within the tolerance.
double best_depth(std::span<const double> z, std::span<const double> u, std::span<const double> w, double lo,
                  double hi) {
  if (!(hi > lo)) return lo;
  const Objective s = [&](double h) { return fit_at_depth(z, u, w, h).residual_sum_of_squares; };
  const double step = (hi - lo) / (kScanPoints - 1);
  int best = 0;
  double best_s = s(lo);
  for (int k = 1; k < kScanPoints; ++k) {
    if (const double sk = s(lo + k * step); sk < best_s) {
      best = k;
      best_s = sk;
    }
  }
  const double a = lo + std::max(best - 1, 0) * step, b = lo + std::min(best + 1, kScanPoints - 1) * step;
  const double refined = golden_section(s, a, b, kDepthTolerance * hi);
  double h = lo + best * step;
  for (double candidate : {refined, lo, hi}) {
    if (const double sc = s(candidate); sc < best_s) {
      h = candidate;
      best_s = sc;
    }
  }
  return h;
}

}  // namespace

double takahashi_shape(double zeta) {
  const double c = 1.0 - std::clamp(zeta, 0.0, 1.0);
  return 1.0 - c * std::sqrt(c);
}

TakahashiFit fit_takahashi(std::span<const double> z, std::span<const double> u, std::span<const double> weights,
                           double h_min, double h_max) {
  if (z.size() != u.size() || z.size() != weights.size()) {
    throw std::invalid_argument("fit_takahashi: z, u and weights differ in length");
  }
  TakahashiFit fit;
  fit.layers = static_cast<std::size_t>(std::count_if(weights.begin(), weights.end(), [](double w) { return w > 0; }));
  if (fit.layers < kTakahashiMinLayers || !(h_min > 0.0) || !(h_max >= h_min)) return fit;
  fit.depth = best_depth(z, u, weights, h_min, h_max);
  const LeastSquaresFit linear = fit_at_depth(z, u, weights, fit.depth);
  fit.surface_velocity = linear.coefficients[0];
  fit.r_squared = linear.r_squared;
  if (fit.surface_velocity == 0.0) return fit;
  double sum = 0.0;
  for (std::size_t l = 0; l < z.size(); ++l) {
    if (!(weights[l] > 0)) continue;
    const double e = u[l] - fit.surface_velocity * takahashi_shape(z[l] / fit.depth);
    sum += e * e;
  }
  fit.residual = std::sqrt(sum / static_cast<double>(fit.layers)) / std::abs(fit.surface_velocity);
  return fit;
}

}  // namespace debrisbox
