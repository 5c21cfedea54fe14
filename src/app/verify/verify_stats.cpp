#include "app/verify/verify_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace debrisbox {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> finite_values(const std::vector<double>& values) {
  std::vector<double> out;
  for (const double v : values) {
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

// a / b for a >= 0: 0 / 0 = 0, a / 0 = +infinity.
double ratio(double a, double b) {
  if (a == 0.0) return 0.0;
  return b == 0.0 ? kInf : a / b;
}

}  // namespace

std::size_t finite_count(const std::vector<double>& values) { return finite_values(values).size(); }

double finite_mean(const std::vector<double>& values) {
  const std::vector<double> v = finite_values(values);
  if (v.empty()) return kNaN;
  double sum = 0.0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double sample_spread(const std::vector<double>& values) {
  const std::vector<double> v = finite_values(values);
  if (v.size() < 2) return kNaN;
  const double m = finite_mean(v);
  double sum = 0.0;
  for (const double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

double finite_median(std::vector<double> values) {
  std::vector<double> v = finite_values(values);
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double normalised_error(double value, double reference, double spread) {
  if (!std::isfinite(value) || !std::isfinite(reference) || !std::isfinite(spread) || spread < 0.0) return kNaN;
  return ratio(std::abs(value - reference), spread);
}

double chaos_excess(double value, double reference, double seed_spread, double perturbation_spread) {
  if (!std::isfinite(value) || !std::isfinite(reference) || !std::isfinite(seed_spread)) return kNaN;
  const double excess = std::max(0.0, std::abs(value - reference) - kSeedTolerance * seed_spread);
  if (excess == 0.0) return 0.0;
  if (!std::isfinite(perturbation_spread) || perturbation_spread < 0.0) return kNaN;
  return ratio(excess, perturbation_spread);
}

Largest largest(const std::vector<double>& values) {
  Largest out{kNaN, values.size()};
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    const bool first = out.index == values.size();
    if (first || std::isnan(v) || (!std::isnan(out.value) && v > out.value)) out = Largest{v, i};
    if (std::isnan(v)) break;
  }
  return out;
}

bool strictly_within(const std::vector<double>& seed_errors) {
  return std::all_of(seed_errors.begin(), seed_errors.end(),
                     [](double e) { return std::isfinite(e) && e <= kSeedTolerance; });
}

bool within(const std::vector<double>& variant_excess, double chaos_bound) {
  if (std::isnan(chaos_bound)) return false;
  return std::all_of(variant_excess.begin(), variant_excess.end(),
                     [&](double e) { return !std::isnan(e) && e <= chaos_bound; });
}

}  // namespace debrisbox
