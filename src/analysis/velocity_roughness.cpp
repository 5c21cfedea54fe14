#include "analysis/velocity_roughness.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/scattering.h"  // median_mobile_radius
#include "common/neighbour_grid.h"

namespace debrisbox {

VelocityRoughness measure_velocity_roughness(const ParticleState& state,
                                             double neighbour_factor) {
  if (!(neighbour_factor > 0.0) || !std::isfinite(neighbour_factor)) {
    throw std::invalid_argument("velocity_roughness: neighbour_factor must be positive");
  }
  VelocityRoughness out;
  std::vector<int> mobile;
  double r_max = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state.mobile(i)) continue;
    mobile.push_back(static_cast<int>(i));
    r_max = std::max(r_max, state.radius[i]);
  }
  if (mobile.size() < 3) return out;  // nobody can have two neighbours

  const double r_med = median_mobile_radius(state);
  // The typical reach is factor * 2 r_med; one cell of that size keeps the median query to a
  // 3 x 3 block. Zero radii (point particles) still need a positive cell.
  double cell = neighbour_factor * 2.0 * r_med;
  if (!(cell > 0.0)) cell = r_max > 0.0 ? neighbour_factor * 2.0 * r_max : 1.0;
  const NeighbourGrid grid(state.x, state.y, mobile, cell);

  double deviation2_sum = 0.0;
  double speed_sum = 0.0;
  for (int id : mobile) {
    const auto i = static_cast<std::size_t>(id);
    const Vec2d p{state.x[i], state.y[i]};
    const double reach = neighbour_factor * (state.radius[i] + r_med);
    const double reach2 = reach * reach;
    double sum_vx = 0.0, sum_vy = 0.0;
    int neighbours = 0;
    grid.visit(p, reach, [&](int other) {
      if (other == id) return false;
      const auto j = static_cast<std::size_t>(other);
      const double dx = state.x[j] - p.x, dy = state.y[j] - p.y;
      if (dx * dx + dy * dy <= reach2) {
        sum_vx += state.vx[j];
        sum_vy += state.vy[j];
        ++neighbours;
      }
      return false;
    });
    if (neighbours < 2) continue;
    const double ex = state.vx[i] - sum_vx / neighbours;
    const double ey = state.vy[i] - sum_vy / neighbours;
    deviation2_sum += ex * ex + ey * ey;
    speed_sum += std::hypot(state.vx[i], state.vy[i]);
    ++out.count;
  }
  if (out.count == 0) return out;
  out.rms_deviation = std::sqrt(deviation2_sum / out.count);
  out.mean_speed = speed_sum / out.count;
  // A flow at rest has no field to be rough; reporting 0 keeps the series finite.
  out.roughness = out.mean_speed > 0.0 ? out.rms_deviation / out.mean_speed : 0.0;
  return out;
}

double velocity_roughness(const ParticleState& state, double neighbour_factor) {
  return measure_velocity_roughness(state, neighbour_factor).roughness;
}

}  // namespace debrisbox
