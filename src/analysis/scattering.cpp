#include "analysis/scattering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/neighbour_grid.h"

namespace debrisbox {

double median_mobile_radius(const ParticleState& state) {
  std::vector<double> r;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.mobile(i)) r.push_back(state.radius[i]);
  }
  if (r.empty()) return 0.0;
  const auto mid = r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  return *mid;
}

namespace {

struct ScatterScan {
  std::vector<std::uint8_t> isolated;
  int isolated_count = 0;
  int mobile = 0;
  double max_height = 0.0;
};

ScatterScan scan(const ParticleState& state, const Bed& bed) {
  ScatterScan out;
  const std::size_t n = state.size();
  out.isolated.assign(n, 0);

  // Every alive particle can be the neighbour that keeps a mobile one attached: fixed bed disks
  // included, removed particles (stale positions outside the domain) not.
  std::vector<int> alive;
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!state.alive[i]) continue;
    alive.push_back(static_cast<int>(i));
    r_max = std::max(r_max, state.radius[i]);
  }

  double max_height = -std::numeric_limits<double>::infinity();
  std::vector<int> off_bed;  // mobile particles whose gap to the bed exceeds their diameter
  for (std::size_t i = 0; i < n; ++i) {
    if (!state.mobile(i)) continue;
    ++out.mobile;
    const double r = state.radius[i];
    const double gap = bed.height({state.x[i], state.y[i]}) - r;
    max_height = std::max(max_height, gap);
    if (gap > 2.0 * r) off_bed.push_back(static_cast<int>(i));
  }
  out.max_height = out.mobile ? max_height : 0.0;
  if (off_bed.empty()) return out;

  // A cell of four median radii is the reach of a median particle towards a median neighbour
  // (3 r + r), so most searches end in the first ring.
  double cell = 4.0 * median_mobile_radius(state);
  if (!(cell > 0.0)) cell = r_max > 0.0 ? 4.0 * r_max : 1.0;
  const NeighbourGrid grid(state.x, state.y, alive, cell);

  for (int id : off_bed) {
    const auto i = static_cast<std::size_t>(id);
    const double ri = state.radius[i];
    const Vec2d p{state.x[i], state.y[i]};
    // j keeps i attached when |x_i - x_j| - r_i - r_j <= 2 r_i, i.e. within 3 r_i + r_j.
    const bool attached = grid.visit(p, 3.0 * ri + r_max, [&](int other) {
      if (other == id) return false;
      const auto j = static_cast<std::size_t>(other);
      const double reach = 3.0 * ri + state.radius[j];
      const double dx = state.x[j] - p.x, dy = state.y[j] - p.y;
      return dx * dx + dy * dy <= reach * reach;
    });
    if (!attached) {
      out.isolated[i] = 1;
      ++out.isolated_count;
    }
  }
  return out;
}

}  // namespace

Scattering measure_scattering(const ParticleState& state, const Bed& bed) {
  const ScatterScan s = scan(state, bed);
  Scattering out;
  out.isolated = s.isolated_count;
  out.mobile = s.mobile;
  out.max_height = s.max_height;
  out.isolated_fraction =
      s.mobile ? static_cast<double>(s.isolated_count) / static_cast<double>(s.mobile) : 0.0;
  return out;
}

std::vector<std::uint8_t> isolated_mask(const ParticleState& state, const Bed& bed) {
  return scan(state, bed).isolated;
}

}  // namespace debrisbox
