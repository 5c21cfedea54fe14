// The loader's checks of overlaps between listed disks (a rough bed of fixed disks may overlap: fixed disks
// never interact with each other): the first overlap, refused by default (`particles.overlaps` "refuse"),
// and every overlap with the largest one, for a list whose overlaps are accepted ("accept").
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "scene/scene.h"

namespace debrisbox {

struct ListOverlap {
  std::size_t k = 0;  // the later disk
  std::size_t j = 0;  // the earlier disk it overlaps (the smallest such index)
  double overlap = 0.0;   // m
  double distance = 0.0;  // m, between the centres
};

// The first disk K (in list order) that overlaps an earlier disk J, with the smallest such J; exact
// contact, and overlaps below a relative 1e-9 (rounding in generated packings), are allowed. Expected time
// O(n) for lists of non-overlapping disks of any size mix.
std::optional<ListOverlap> first_overlap(const std::vector<ParticleSpec>& disks);

// The overlaps of a list whose disks may overlap (pairs of fixed disks left out, as above).
struct ListOverlaps {
  std::optional<ListOverlap> largest;  // the pair with the largest overlap / smaller radius (ties: earliest)
  double largest_ratio = 0.0;          // its overlap / the smaller of its radii
  std::size_t pairs = 0;               // pairs with an overlap > 0
  double overlap_squared_sum = 0.0;    // m^2, sum of overlap^2 over them (elastic energy = Kn / 2 times this)
  bool beyond_limit = false;           // stopped early: `largest` is the first pair above the limit (below)
};

// Every overlap between listed disks, as the simulation's springs will see them at the start. When a disk K
// overlaps an earlier one by more than `limit` x the smaller radius, the scan stops there: `largest` is then
// K's largest such overlap with an earlier disk and `beyond_limit` is set (pairs and the sum cover the disks
// before K only). Stopping there keeps the expected time O(n): disks whose overlaps are all within a limit
// below 2 keep their centres apart (by (2 - limit) x the smaller radius), so that a grid cell holds a bounded
// number of them, whereas a pile of disks on one spot would make the scan quadratic.
ListOverlaps list_overlaps(const std::vector<ParticleSpec>& disks,
                           double limit = std::numeric_limits<double>::infinity());

}  // namespace debrisbox
