#include "analysis/head_overturn.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/line_fit.h"

namespace debrisbox {

std::vector<int> head_of_mass(const ParticleState& state, Vec2d d, int n, const std::vector<std::uint8_t>& isolated) {
  if (n < 1) throw std::invalid_argument("head_of_mass: n must be at least 1");
  if (isolated.size() != state.size()) throw std::invalid_argument("head_of_mass: isolated mask of the wrong size");
  std::vector<std::pair<double, int>> mass;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.mobile(i) && !isolated[i]) mass.emplace_back(state.x[i] * d.x + state.y[i] * d.y, static_cast<int>(i));
  }
  const std::size_t keep = std::min(mass.size(), static_cast<std::size_t>(n));
  const auto front_first = [](const std::pair<double, int>& a, const std::pair<double, int>& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  };
  std::partial_sort(mass.begin(), mass.begin() + static_cast<std::ptrdiff_t>(keep), mass.end(), front_first);
  std::vector<int> ids;
  ids.reserve(keep);
  for (std::size_t k = 0; k < keep; ++k) ids.push_back(mass[k].second);
  return ids;
}

namespace {

struct Centre {
  Vec2d position, velocity;
  double mass = 0.0;
};

Centre centre_of(const ParticleState& s, const std::vector<int>& head) {
  Centre c;
  for (int id : head) {
    const auto i = static_cast<std::size_t>(id);
    const double m = s.mass[i];
    c.mass += m;
    c.position.x += m * s.x[i];
    c.position.y += m * s.y[i];
    c.velocity.x += m * s.vx[i];
    c.velocity.y += m * s.vy[i];
  }
  if (c.mass > 0.0) {
    for (double* v : {&c.position.x, &c.position.y, &c.velocity.x, &c.velocity.y}) *v /= c.mass;
  }
  return c;
}

// +1 when turning from d towards "up" is anticlockwise (then forward rolling is clockwise, a negative
// z angular momentum), -1 when clockwise. "Up" points from the bed to the centroid; on the bed itself
// (a degenerate head) d's left normal is taken, which is up for a flow running left to right.
double up_side(const Bed& bed, Vec2d d, Vec2d centroid) {
  const Vec2d foot = bed.closest_point(centroid);
  const double ux = centroid.x - foot.x, uy = centroid.y - foot.y;
  const double cross = d.x * uy - d.y * ux;
  return cross < 0.0 ? -1.0 : 1.0;
}

}  // namespace

HeadRotation head_rotation(const ParticleState& state, const Bed& bed, Vec2d d, const std::vector<int>& head) {
  HeadRotation out;
  out.count = static_cast<int>(head.size());
  if (head.empty()) return out;
  const Centre c = centre_of(state, head);
  out.mean_velocity = c.velocity.x * d.x + c.velocity.y * d.y;
  double angular = 0.0, scale = 0.0;
  std::vector<double> height, along;
  for (int id : head) {
    const auto i = static_cast<std::size_t>(id);
    const double rx = state.x[i] - c.position.x, ry = state.y[i] - c.position.y;
    const double vx = state.vx[i] - c.velocity.x, vy = state.vy[i] - c.velocity.y;
    angular += state.mass[i] * (rx * vy - ry * vx);
    scale += state.mass[i] * std::hypot(rx, ry) * std::hypot(vx, vy);
    height.push_back(bed.height({state.x[i], state.y[i]}));
    along.push_back(state.vx[i] * d.x + state.vy[i] * d.y);
  }
  // Forward rolling has the angular momentum of the opposite sense to the turn from d to up.
  if (scale > 0.0) out.forward_rotation = -up_side(bed, d, c.position) * angular / scale;
  const LineFit fit = fit_line(height, along);
  out.shear_rate = std::isfinite(fit.slope) ? fit.slope : 0.0;
  return out;
}

namespace {

// The middle value, or the mean of the two middle ones: with the upper middle instead, a head of two
// equal layers would have no top half.
double median_of(std::vector<double> v) {
  const std::size_t n = v.size();
  const auto upper = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), upper, v.end());
  if (n % 2 == 1) return *upper;
  return 0.5 * (*upper + *std::max_element(v.begin(), upper));
}

}  // namespace

namespace {

// The zone a head particle is in now: the bed layer first (a boulder in a one-layer head is on the bed
// though its centre is above the others'), else the top, else none.
HeadZone zone_of(double height, double radius, double median, double bed_gap) {
  if (height - radius < bed_gap) return HeadZone::bed;
  return height > median ? HeadZone::top : HeadZone::none;
}

// A stay that ends: counted when it went from one zone to the other.
void end_stay(HeadZone entered, HeadZone last, HeadTurnover& events) {
  if (entered == HeadZone::top && last == HeadZone::bed) ++events.through_down;
  if (entered == HeadZone::bed && last == HeadZone::top) ++events.through_up;
}

}  // namespace

HeadTurnover update_head_zones(const ParticleState& state, const Bed& bed, const std::vector<int>& head,
                               double bed_gap, HeadZones& zones) {
  if (zones.entered.size() != state.size() || zones.last.size() != state.size()) {
    throw std::invalid_argument("update_head_zones: zones of the wrong size");
  }
  HeadTurnover events;
  std::vector<std::uint8_t> in_head(state.size(), 0);
  std::vector<double> height;
  height.reserve(head.size());
  for (int id : head) {
    const auto i = static_cast<std::size_t>(id);
    in_head[i] = 1;
    height.push_back(bed.height({state.x[i], state.y[i]}));
  }
  const double median = head.empty() ? 0.0 : median_of(height);
  for (std::size_t k = 0; k < head.size(); ++k) {
    const auto i = static_cast<std::size_t>(head[k]);
    const auto before = static_cast<HeadZone>(zones.last[i]);
    const HeadZone seen = zone_of(height[k], state.radius[i], median, bed_gap);
    if (seen == HeadZone::none) continue;  // between the zones a particle keeps the last one it was in
    if (before == HeadZone::top && seen == HeadZone::bed) ++events.laid_down;
    if (before == HeadZone::bed && seen == HeadZone::top) ++events.lifted;
    if (before == HeadZone::none) zones.entered[i] = static_cast<std::uint8_t>(seen);
    zones.last[i] = static_cast<std::uint8_t>(seen);
  }
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (in_head[i] || zones.last[i] == static_cast<std::uint8_t>(HeadZone::none)) continue;
    end_stay(static_cast<HeadZone>(zones.entered[i]), static_cast<HeadZone>(zones.last[i]), events);
    zones.entered[i] = zones.last[i] = static_cast<std::uint8_t>(HeadZone::none);
  }
  return events;
}

namespace {

double balance(std::int64_t forward, std::int64_t backward) {
  const std::int64_t all = forward + backward;
  return all > 0 ? static_cast<double>(forward - backward) / static_cast<double>(all) : 0.0;
}

}  // namespace

double caterpillar_index(const HeadTurnover& t) { return balance(t.laid_down, t.lifted); }

double through_index(const HeadTurnover& t) { return balance(t.through_down, t.through_up); }

}  // namespace debrisbox
