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

// One grid per level over the whole list: visit(k, f) calls f(j) for every disk j that may touch disk k
// (a superset; f checks the distance).
class LevelGrids {
 public:
  explicit LevelGrids(const std::vector<ParticleSpec>& ps) : ps_(ps), levels_(levels_of(ps)) {
    std::vector<double> x(ps.size()), y(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      x[i] = ps[i].position.x;
      y[i] = ps[i].position.y;
    }
    for (const auto& [l, level] : levels_) grids_.emplace_back(&level, NeighbourGrid(x, y, level.members, level.cell));
  }

  template <class F>
  void visit(std::size_t k, F&& f) const {
    const ParticleSpec& pk = ps_[k];
    for (const auto& [level, grid] : grids_) {
      const double reach = pk.radius + level->cell / 2;  // every radius on this level <= cell/2
      // A query square of more cells than the level has disks (a boulder over a level of fine grains) is
      // cheaper as a scan of the disks.
      const double span = 2.0 * reach / level->cell + 2.0;
      if (span * span > static_cast<double>(level->members.size())) {
        for (int j : level->members) f(j);
      } else {
        grid.visit(pk.position, reach, f);
      }
    }
  }

 private:
  const std::vector<ParticleSpec>& ps_;
  std::map<int, Level> levels_;
  std::vector<std::pair<const Level*, NeighbourGrid>> grids_;
};

// Overlap of two listed disks that interact (not both fixed), else nullopt.
std::optional<ListOverlap> pair_overlap(const std::vector<ParticleSpec>& ps, std::size_t k, std::size_t j) {
  const ParticleSpec& pk = ps[k];
  const ParticleSpec& pj = ps[j];
  if (pk.fixed && pj.fixed) return std::nullopt;  // a rough bed of overlapping fixed disks never interacts with itself
  const double dx = pk.position.x - pj.position.x, dy = pk.position.y - pj.position.y;
  const double d = std::sqrt(dx * dx + dy * dy);
  return ListOverlap{k, j, pk.radius + pj.radius - d, d};
}

}  // namespace

std::optional<ListOverlap> first_overlap(const std::vector<ParticleSpec>& ps) {
  if (ps.size() < 2) return std::nullopt;
  const LevelGrids grids(ps);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    std::optional<ListOverlap> best;
    const auto consider = [&](int id) {
      const auto j = static_cast<std::size_t>(id);
      if (j >= k || (best && j >= best->j)) return false;
      const std::optional<ListOverlap> o = pair_overlap(ps, k, j);
      if (o && o->overlap > 1e-9 * (ps[k].radius + ps[j].radius)) best = o;
      return false;  // every candidate: the smallest j is wanted
    };
    grids.visit(k, consider);
    if (best) return best;
  }
  return std::nullopt;
}

ListOverlaps list_overlaps(const std::vector<ParticleSpec>& ps, double limit) {
  ListOverlaps out;
  if (ps.size() < 2) return out;
  const LevelGrids grids(ps);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    std::optional<ListOverlap> beyond;  // K's largest overlap above the limit
    double beyond_ratio = 0.0;
    ListOverlaps mine;                  // K's overlaps with earlier disks
    const auto consider = [&](int id) {
      const auto j = static_cast<std::size_t>(id);
      if (j >= k) return false;
      const std::optional<ListOverlap> o = pair_overlap(ps, k, j);
      if (!o || !(o->overlap > 0.0)) return false;
      const double ratio = o->overlap / std::min(ps[k].radius, ps[j].radius);
      const auto better = [&](double r, const std::optional<ListOverlap>& than, double than_ratio) {
        return !than || r > than_ratio || (r == than_ratio && j < than->j);
      };
      if (ratio > limit) {
        if (better(ratio, beyond, beyond_ratio)) {
          beyond = o;
          beyond_ratio = ratio;
        }
        return false;
      }
      ++mine.pairs;
      mine.overlap_squared_sum += o->overlap * o->overlap;
      if (better(ratio, mine.largest, mine.largest_ratio)) {
        mine.largest = o;
        mine.largest_ratio = ratio;
      }
      return false;
    };
    grids.visit(k, consider);
    if (beyond) {
      out.largest = beyond;
      out.largest_ratio = beyond_ratio;
      out.beyond_limit = true;
      return out;
    }
    out.pairs += mine.pairs;
    out.overlap_squared_sum += mine.overlap_squared_sum;
    // A strictly larger ratio only: among equal ratios the earliest K keeps it.
    if (mine.largest && (!out.largest || mine.largest_ratio > out.largest_ratio)) {
      out.largest = mine.largest;
      out.largest_ratio = mine.largest_ratio;
    }
  }
  return out;
}

}  // namespace debrisbox
