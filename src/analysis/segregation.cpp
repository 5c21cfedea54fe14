#include "analysis/segregation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <utility>

#include "common/line_fit.h"

namespace debrisbox {

namespace {

// Head ranks of `members` in `state` (1 = largest s; ties to the lower id), -1 elsewhere.
std::vector<int> ranks_over(const ParticleState& state, Vec2d d, const std::vector<int>& members) {
  std::vector<std::pair<double, int>> order;
  order.reserve(members.size());
  for (int id : members) {
    const auto i = static_cast<std::size_t>(id);
    order.emplace_back(state.x[i] * d.x + state.y[i] * d.y, id);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<int> rank(state.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k) {
    rank[static_cast<std::size_t>(order[k].second)] = static_cast<int>(k) + 1;
  }
  return rank;
}

std::vector<int> mobile_ids(const ParticleState& state) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.mobile(i)) ids.push_back(static_cast<int>(i));
  }
  return ids;
}

std::vector<int> common_mobile_ids(const ParticleState& a, const ParticleState& b) {
  std::vector<int> ids;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (a.mobile(i) && b.mobile(i)) ids.push_back(static_cast<int>(i));
  }
  return ids;
}

}  // namespace

std::vector<int> head_ranks(const ParticleState& state, Vec2d d) {
  return ranks_over(state, d, mobile_ids(state));
}

std::vector<int> passes(const ParticleState& initial, const ParticleState& final, Vec2d d) {
  const std::vector<int> common = common_mobile_ids(initial, final);
  const std::vector<int> before = ranks_over(initial, d, common);
  const std::vector<int> after = ranks_over(final, d, common);
  std::vector<int> out(initial.size(), 0);
  // Counting pairwise overtakes directly would be O(m^2); over a fixed set of particles the
  // difference of ranks is the same number: rank = 1 + #ahead, so
  // rank_before - rank_after = #ahead before - #ahead after
  //                          = #(ahead before, behind after) - #(behind before, ahead after).
  for (int id : common) {
    const auto i = static_cast<std::size_t>(id);
    out[i] = before[i] - after[i];
  }
  return out;
}

std::vector<RadiusClassPasses> passes_by_radius(const ParticleState& initial,
                                                const ParticleState& final, Vec2d d,
                                                double class_width) {
  if (!(class_width > 0.0) || !std::isfinite(class_width)) {
    throw std::invalid_argument("passes_by_radius: class_width must be positive");
  }
  const std::vector<int> common = common_mobile_ids(initial, final);
  const std::vector<int> moved = passes(initial, final, d);
  std::map<std::int64_t, std::pair<double, int>> classes;  // k -> (sum of passes, count)
  for (int id : common) {
    const auto i = static_cast<std::size_t>(id);
    const auto k = static_cast<std::int64_t>(std::floor(initial.radius[i] / class_width));
    auto& [sum, count] = classes[k];
    sum += moved[i];
    ++count;
  }
  std::vector<RadiusClassPasses> out;
  out.reserve(classes.size());
  for (const auto& [k, agg] : classes) {
    RadiusClassPasses c;
    c.r_lo = static_cast<double>(k) * class_width;
    c.r_hi = static_cast<double>(k + 1) * class_width;
    c.count = agg.second;
    c.mean_passes = agg.first / agg.second;
    out.push_back(c);
  }
  return out;
}

HeadRadii head_radii(const ParticleState& state, Vec2d d, int n) {
  if (n < 1) throw std::invalid_argument("head_radii: n must be >= 1");
  const std::vector<int> rank = head_ranks(state, d);
  std::vector<std::pair<int, double>> head;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (rank[i] >= 1 && rank[i] <= n) head.emplace_back(rank[i], state.radius[i]);
  }
  std::sort(head.begin(), head.end());
  HeadRadii out;
  if (head.empty()) return out;
  for (const auto& [k, r] : head) {
    out.rank.push_back(k);
    out.radius.push_back(r);
  }
  const std::vector<double> x(out.rank.begin(), out.rank.end());
  const LineFit fit = fit_line(x, out.radius);
  out.mean_radius = fit.mean_y;
  out.slope = fit.slope;
  out.intercept = fit.intercept;
  return out;
}

}  // namespace debrisbox
