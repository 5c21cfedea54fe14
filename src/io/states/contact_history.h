// The history of a touching contact as files carry it (checkpoints): which disks or which disk and wall
// element, the tangential spring's stretch, and the law's forces of the last step (the semi-implicit scheme's,
// model/contact_law.h; recorded under both). Plain records, so that the file formats need not know the
// simulation that keeps them.
#pragma once

#include <cstdint>

namespace debrisbox {

struct PairHistory {
  std::int32_t i, j;
  double shear;   // m
  double fn = 0;  // N
  double fs = 0;  // N
};
struct WallHistory {
  std::int32_t i, seg;
  double shear;   // m
  double fn = 0;  // N
  double fs = 0;  // N
};

}  // namespace debrisbox
