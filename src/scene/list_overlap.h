// The loader's check that listed disks do not overlap (a rough bed of fixed disks may: fixed disks never
// interact with each other).
#pragma once

#include <cstddef>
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

}  // namespace debrisbox
