#include "analysis/head_sample.h"

#include <algorithm>
#include <utility>

namespace debrisbox {

namespace {

double along(const ParticleState& state, std::size_t i, Vec2d d) {
  return state.x[i] * d.x + state.y[i] * d.y;
}

double along_velocity(const ParticleState& state, std::size_t i, Vec2d d) {
  return state.vx[i] * d.x + state.vy[i] * d.y;
}

}  // namespace

std::vector<int> head_sample(const ParticleState& state, Vec2d d, double s_plain_start) {
  std::vector<std::pair<double, int>> on_plain;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state.mobile(i)) continue;
    const double s = along(state, i, d);
    if (s > s_plain_start) on_plain.emplace_back(s, static_cast<int>(i));
  }
  const std::size_t n = on_plain.size();
  if (n == 0) return {};
  // Two-thirds rounded down, as in the paper's 90 -> 60; but one or two particles on the plain
  // would round to nothing, and they are the head, so keep at least one.
  const std::size_t keep = std::max<std::size_t>(1, (2 * n) / 3);
  const auto front_first = [](const std::pair<double, int>& a, const std::pair<double, int>& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  };
  std::partial_sort(on_plain.begin(), on_plain.begin() + static_cast<std::ptrdiff_t>(keep),
                    on_plain.end(), front_first);
  std::vector<int> ids;
  ids.reserve(keep);
  for (std::size_t k = 0; k < keep; ++k) ids.push_back(on_plain[k].second);
  return ids;
}

double mean_flow_velocity(const ParticleState& state, Vec2d d, const std::vector<int>& subset) {
  double sum = 0.0;
  std::size_t n = 0;
  for (int id : subset) {
    const auto i = static_cast<std::size_t>(id);
    // A member may have left the domain since the sample was drawn; its velocity is stale.
    if (!state.mobile(i)) continue;
    sum += along_velocity(state, i, d);
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double mean_flow_velocity(const ParticleState& state, Vec2d d) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state.mobile(i)) continue;
    sum += along_velocity(state, i, d);
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace debrisbox
