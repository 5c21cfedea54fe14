// The history of a touching contact as files carry it (checkpoints): which disks or which disk and wall
// element, and the tangential spring's stretch. Plain records, so that the file formats need not know the
// simulation that keeps them.
#pragma once

#include <cstdint>

namespace debrisbox {

struct PairHistory {
  std::int32_t i, j;
  double shear;  // m
};
struct WallHistory {
  std::int32_t i, seg;
  double shear;  // m
};

}  // namespace debrisbox
