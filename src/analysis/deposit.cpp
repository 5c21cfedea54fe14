#include "analysis/deposit.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "analysis/scattering.h"

namespace debrisbox {

Deposit measure_deposit(const ParticleState& state, const Bed& bed, Vec2d d) {
  return measure_deposit(state, bed, d, isolated_mask(state, bed));
}

Deposit measure_deposit(const ParticleState& state, const Bed& bed, Vec2d d,
                        const std::vector<std::uint8_t>& exclude) {
  if (exclude.size() != state.size()) {
    throw std::invalid_argument("measure_deposit: the exclusion mask does not match the state");
  }
  Deposit out;
  double s_min = std::numeric_limits<double>::infinity();
  double s_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state.mobile(i) || exclude[i]) continue;
    const double r = state.radius[i];
    const double s = state.x[i] * d.x + state.y[i] * d.y;
    s_min = std::min(s_min, s - r);
    s_max = std::max(s_max, s + r);
    out.max_thickness = std::max(out.max_thickness, bed.height({state.x[i], state.y[i]}) + r);
    ++out.count;
  }
  if (out.count == 0) return out;
  out.s_min = s_min;
  out.s_max = s_max;
  out.length = s_max - s_min;
  return out;
}

}  // namespace debrisbox
