#include "app/calibrate/calibrate_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace debrisbox {

namespace {

constexpr unsigned kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71};

double radical_inverse(std::size_t index, unsigned base) {
  double value = 0.0, scale = 1.0 / base;
  for (; index > 0; index /= base, scale /= base) value += static_cast<double>(index % base) * scale;
  return value;
}

// splitmix64: a counter-based generator, the same on every platform (unlike std's distributions).
struct Draws {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {  // Box-Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
  }
};

double reflect(double u) {
  u = std::fmod(std::abs(u), 2.0);
  return u > 1.0 ? 2.0 - u : u;
}

std::vector<double> weights_at(const std::vector<double>& losses, double best, double temperature) {
  std::vector<double> w(losses.size(), 0.0);
  double sum = 0.0;
  for (std::size_t k = 0; k < losses.size(); ++k) {
    if (std::isnan(losses[k])) continue;
    w[k] = std::exp(-(losses[k] - best) / (2.0 * temperature));
    sum += w[k];
  }
  for (double& x : w) x /= sum;
  return w;
}

}  // namespace

std::vector<UnitPoint> halton_points(std::size_t count, std::size_t dims, std::size_t first) {
  std::vector<UnitPoint> out;
  for (std::size_t k = 0; k < count; ++k) {
    UnitPoint p(dims);
    for (std::size_t d = 0; d < dims; ++d) p[d] = radical_inverse(first + k, kPrimes[d % std::size(kPrimes)]);
    out.push_back(std::move(p));
  }
  return out;
}

double effective_points(const std::vector<double>& weights) {
  double s2 = 0.0;
  for (double w : weights) s2 += w * w;
  return s2 > 0.0 ? 1.0 / s2 : 0.0;
}

std::vector<double> likelihood_weights(const std::vector<double>& losses) {
  double best = std::numeric_limits<double>::infinity(), worst = -best;
  std::size_t valid = 0;
  for (double l : losses) {
    if (std::isnan(l)) continue;
    best = std::min(best, l);
    worst = std::max(worst, l);
    ++valid;
  }
  if (valid == 0) return std::vector<double>(losses.size(), 0.0);
  if (!(worst > best)) return weights_at(losses, best, 1.0);
  // The temperature whose weights have an effective number of points of a third of the points (bisection in log T:
  // the effective number grows with T from 1 to all the valid points).
  const double wanted = std::max(2.0, static_cast<double>(valid) / 3.0);
  double lo = std::log((worst - best) * 1e-9), hi = std::log((worst - best) * 1e3);
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (effective_points(weights_at(losses, best, std::exp(mid))) < wanted ? lo : hi) = mid;
  }
  return weights_at(losses, best, std::exp(hi));
}

std::vector<UnitPoint> draw_round(const std::vector<UnitPoint>& points, const std::vector<double>& weights,
                                  std::size_t count, std::uint64_t seed, int round) {
  Draws draws{seed * 0x100000001b3ULL + static_cast<std::uint64_t>(round) * 0x9e3779b97f4a7c15ULL};
  const std::size_t dims = points.empty() ? 0 : points.front().size();
  std::vector<UnitPoint> out;
  const double n_eff = effective_points(weights);
  if (n_eff == 0.0) {
    for (std::size_t k = 0; k < count; ++k) {
      UnitPoint p(dims);
      for (double& u : p) u = draws.uniform();
      out.push_back(std::move(p));
    }
    return out;
  }
  // The weighted spread per coordinate, and the kernel's width.
  std::vector<double> mean(dims, 0.0), spread(dims, 0.0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (std::size_t d = 0; d < dims; ++d) mean[d] += weights[k] * points[k][d];
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (std::size_t d = 0; d < dims; ++d) spread[d] += weights[k] * (points[k][d] - mean[d]) * (points[k][d] - mean[d]);
  }
  const double nd = static_cast<double>(dims);
  const double factor = std::pow(4.0 / (nd + 2.0), 1.0 / (nd + 4.0)) * std::pow(n_eff, -1.0 / (nd + 4.0));
  // Systematic resampling: one uniform offset, `count` evenly spaced picks through the cumulative weights.
  const double offset = draws.uniform();
  double cumulative = 0.0;
  std::size_t k = 0;
  for (std::size_t pick = 0; pick < count; ++pick) {
    const double at = (static_cast<double>(pick) + offset) / static_cast<double>(count);
    while (k + 1 < points.size() && cumulative + weights[k] <= at) cumulative += weights[k++];
    UnitPoint p(dims);
    for (std::size_t d = 0; d < dims; ++d) {
      const double width = std::max(0.02, factor * std::sqrt(spread[d]));
      p[d] = reflect(points[k][d] + width * draws.normal());
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace debrisbox
