#include "analysis/deposit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/scattering.h"

namespace debrisbox {

Deposit measure_deposit(const ParticleState& state, const Bed& bed, Vec2d d, std::optional<double> plain_start) {
  return measure_deposit(state, bed, d, isolated_mask(state, bed), plain_start);
}

namespace {

// The extent between the centres at which 2.5 % and 97.5 % of the area (weights r^2) lies behind, of the
// pairs (s, r^2) sorted here.
double central_extent(std::vector<std::pair<double, double>>& s_area) {
  std::sort(s_area.begin(), s_area.end());
  double total = 0.0;
  for (const auto& [s, a] : s_area) total += a;
  double seen = 0.0, lo = NAN, hi = NAN;
  for (const auto& [s, a] : s_area) {
    seen += a;
    if (std::isnan(lo) && seen >= 0.025 * total) lo = s;
    if (std::isnan(hi) && seen >= 0.975 * total) hi = s;
  }
  return hi - lo;
}

}  // namespace

Deposit measure_deposit(const ParticleState& state, const Bed& bed, Vec2d d, const std::vector<std::uint8_t>& exclude,
                        std::optional<double> plain_start) {
  if (exclude.size() != state.size()) {
    throw std::invalid_argument("measure_deposit: the exclusion mask does not match the state");
  }
  Deposit out;
  double s_min = std::numeric_limits<double>::infinity();
  double s_max = -std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> s_area;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state.mobile(i)) continue;
    const double s = state.x[i] * d.x + state.y[i] * d.y;
    if (plain_start && s < *plain_start) {
      ++out.behind;
      continue;
    }
    if (exclude[i]) continue;
    const double r = state.radius[i];
    s_min = std::min(s_min, s - r);
    s_max = std::max(s_max, s + r);
    s_area.emplace_back(s, r * r);
    out.max_thickness = std::max(out.max_thickness, bed.height({state.x[i], state.y[i]}) + r);
    ++out.count;
  }
  if (out.count == 0) return out;
  out.s_min = s_min;
  out.s_max = s_max;
  out.length = s_max - s_min;
  out.central_length = central_extent(s_area);
  return out;
}

RestingMass measure_resting_mass(const ParticleState& state, const Bed& bed, Vec2d d, double rest_speed,
                                 std::optional<double> plain_start) {
  const std::vector<std::uint8_t> isolated = isolated_mask(state, bed);
  std::vector<std::uint8_t> exclude(state.size(), 1);  // all but the resting bulk
  int mobile = 0, resting = 0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state.mobile(i)) continue;
    ++mobile;
    const double s = state.x[i] * d.x + state.y[i] * d.y;
    const bool on_plain = !plain_start || s >= *plain_start;
    if (!on_plain || !(std::hypot(state.vx[i], state.vy[i]) < rest_speed)) continue;
    ++resting;
    exclude[i] = isolated[i];
  }
  RestingMass out;
  if (mobile == 0) return out;
  out.fraction = static_cast<double>(resting) / mobile;
  const Deposit bulk = measure_deposit(state, bed, d, exclude, plain_start);
  out.length = bulk.length;
  out.max_thickness = bulk.max_thickness;
  out.count = bulk.count;
  return out;
}

}  // namespace debrisbox
