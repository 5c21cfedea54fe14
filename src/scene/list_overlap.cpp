#include "scene/list_overlap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "common/neighbour_grid.h"

namespace debrisbox {

namespace {

// Disks with radius in (r0 2^(L-1), r0 2^L] form level L, gridded with cells of side 2 r0 2^L: a cell then
// holds a bounded number of non-overlapping disks of its level, whatever the size mix of the list.
struct Level {
  double cell = 0.0;
  std::vector<int> members;
};

std::map<int, Level> levels_of(const std::vector<ParticleSpec>& ps) {
  double r0 = std::numeric_limits<double>::infinity();
  for (const auto& p : ps) r0 = std::min(r0, p.radius);
  std::map<int, Level> levels;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    int level = 0;
    while (std::ldexp(r0, level) < ps[i].radius && level < 4096) ++level;
    Level& l = levels[level];
    l.cell = 2.0 * std::ldexp(r0, level);
    l.members.push_back(static_cast<int>(i));
  }
  return levels;
}

}  // namespace

std::optional<ListOverlap> first_overlap(const std::vector<ParticleSpec>& ps) {
  if (ps.size() < 2) return std::nullopt;
  std::vector<double> x(ps.size()), y(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    x[i] = ps[i].position.x;
    y[i] = ps[i].position.y;
  }
  const std::map<int, Level> levels = levels_of(ps);
  std::vector<std::pair<const Level*, NeighbourGrid>> grids;
  for (const auto& [l, level] : levels) grids.emplace_back(&level, NeighbourGrid(x, y, level.members, level.cell));

  for (std::size_t k = 0; k < ps.size(); ++k) {
    const ParticleSpec& pk = ps[k];
    std::optional<ListOverlap> best;
    const auto consider = [&](int id) {
      const auto j = static_cast<std::size_t>(id);
      if (j >= k || (best && j >= best->j)) return false;
      const ParticleSpec& pj = ps[j];
      if (pk.fixed && pj.fixed) return false;  // a rough bed of overlapping fixed disks never interacts with itself
      const double dx = pk.position.x - pj.position.x, dy = pk.position.y - pj.position.y;
      const double sum = pk.radius + pj.radius;
      const double d = std::sqrt(dx * dx + dy * dy);
      const double overlap = sum - d;
      if (overlap > 1e-9 * sum) best = ListOverlap{k, j, overlap, d};
      return false;  // every candidate: the smallest j is wanted
    };
    for (const auto& [level, grid] : grids) {
      const double reach = pk.radius + level->cell / 2;  // every radius on this level <= cell/2
      // A query square of more cells than the level has disks (a boulder over a level of fine grains) is
      // cheaper as a scan of the disks.
      const double span = 2.0 * reach / level->cell + 2.0;
      if (span * span > static_cast<double>(level->members.size())) {
        for (int j : level->members) consider(j);
      } else {
        grid.visit(pk.position, reach, consider);
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

}  // namespace debrisbox
