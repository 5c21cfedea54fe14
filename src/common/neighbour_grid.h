// A hashed uniform grid over a chosen set of points (particle ids into coordinate arrays), for
// fixed-range neighbour queries: the scattering and velocity-roughness analyses, and the loader's check
// that listed disks do not overlap.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/vec2.h"

namespace debrisbox {

// Hashed uniform grid over a chosen set of particle ids, for fixed-range neighbour queries.
// Cells are keyed by their integer coordinates in a hash map, so memory follows the number of
// occupied cells, not the bounding box of the particles.
class NeighbourGrid {
 public:
  // cell > 0 (m). `members` are ids into the coordinate arrays `x` and `y` (e.g. a ParticleState's); the
  // grid keeps only their cells. std::invalid_argument for a cell that is not positive and finite.
  NeighbourGrid(const std::vector<double>& x, const std::vector<double>& y, const std::vector<int>& members,
                double cell);

  // Calls f(j) for every member j whose cell overlaps the square [p - range, p + range]
  // (a superset of the disc of radius `range`: callers check the true distance). Cells are
  // visited in rings of growing distance from p's cell so that a search for "any neighbour"
  // usually ends in the first cell. f returns true to stop; visit returns whether it stopped.
  template <class F>
  bool visit(Vec2d p, double range, F&& f) const;

 private:
  static constexpr std::int64_t kLimit = std::int64_t{1} << 30;  // |cell index| clamp
  std::int64_t index(double v) const;
  static std::uint64_t key(std::int64_t ix, std::int64_t iy) {
    return (static_cast<std::uint64_t>(ix) << 32) ^ (static_cast<std::uint64_t>(iy) & 0xffffffffu);
  }
  template <class F>
  bool visit_cell(std::int64_t ix, std::int64_t iy, F& f) const;

  double cell_;
  std::vector<int> sorted_;  // member ids grouped by cell
  std::unordered_map<std::uint64_t, std::pair<int, int>> cells_;  // key -> [begin, end) in sorted_
};

template <class F>
bool NeighbourGrid::visit_cell(std::int64_t ix, std::int64_t iy, F& f) const {
  const auto it = cells_.find(key(ix, iy));
  if (it == cells_.end()) return false;
  for (int k = it->second.first; k < it->second.second; ++k) {
    if (f(sorted_[static_cast<std::size_t>(k)])) return true;
  }
  return false;
}

template <class F>
bool NeighbourGrid::visit(Vec2d p, double range, F&& f) const {
  const std::int64_t x_lo = index(p.x - range), x_hi = index(p.x + range);
  const std::int64_t y_lo = index(p.y - range), y_hi = index(p.y + range);
  const std::int64_t cx = index(p.x), cy = index(p.y);
  const std::int64_t rings = std::max({cx - x_lo, x_hi - cx, cy - y_lo, y_hi - cy});
  for (std::int64_t k = 0; k <= rings; ++k) {
    // Ring k: rows cy - k and cy + k in full, then columns cx - k and cx + k between them,
    // each clipped to the query square.
    const std::int64_t ix_a = std::max(cx - k, x_lo), ix_b = std::min(cx + k, x_hi);
    for (const std::int64_t iy : {cy - k, cy + k}) {
      if (iy < y_lo || iy > y_hi) continue;
      for (std::int64_t ix = ix_a; ix <= ix_b; ++ix) {
        if (visit_cell(ix, iy, f)) return true;
      }
      if (k == 0) break;  // rows cy - 0 and cy + 0 are the same row
    }
    if (k == 0) continue;
    const std::int64_t iy_a = std::max(cy - k + 1, y_lo), iy_b = std::min(cy + k - 1, y_hi);
    for (const std::int64_t ix : {cx - k, cx + k}) {
      if (ix < x_lo || ix > x_hi) continue;
      for (std::int64_t iy = iy_a; iy <= iy_b; ++iy) {
        if (visit_cell(ix, iy, f)) return true;
      }
    }
  }
  return false;
}

}  // namespace debrisbox
