#include "common/neighbour_grid.h"

#include <cmath>
#include <stdexcept>

namespace debrisbox {

NeighbourGrid::NeighbourGrid(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<int>& members, double cell)
    : cell_(cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) {
    throw std::invalid_argument("NeighbourGrid: the cell size must be positive and finite");
  }
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(members.size());
  for (int id : members) {
    const auto i = static_cast<std::size_t>(id);
    keyed.emplace_back(key(index(x[i]), index(y[i])), id);
  }
  // Sorting by (key, id) groups each cell contiguously and keeps ids ascending inside a cell,
  // so visits are deterministic whatever the order of `members`.
  std::sort(keyed.begin(), keyed.end());
  sorted_.reserve(keyed.size());
  cells_.reserve(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    sorted_.push_back(keyed[k].second);
    const int at = static_cast<int>(k);
    auto [it, inserted] = cells_.try_emplace(keyed[k].first, at, at + 1);
    if (!inserted) it->second.second = at + 1;
  }
}

std::int64_t NeighbourGrid::index(double v) const {
  // Clamped so that a particle flung absurdly far (or a huge query range) cannot overflow;
  // clamped cells merely hold more than their share, which costs time, never correctness.
  const double k = std::floor(v / cell_);
  if (!(k > -static_cast<double>(kLimit))) return -kLimit;
  if (!(k < static_cast<double>(kLimit))) return kLimit;
  return static_cast<std::int64_t>(k);
}

}  // namespace debrisbox
