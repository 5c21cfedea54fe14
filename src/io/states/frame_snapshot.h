// What the renderer reads: a copy of the drawable state at one instant, decoupled from the simulation's
// own arrays so that it can be handed to another thread (the frame worker) while the simulation goes on.
#pragma once

#include <vector>

namespace debrisbox {

struct FrameDisk {
  double x, y;          // centre, m
  double r;             // radius, m
  double vx, vy;        // velocity, m/s
  int radius_class;     // 0 small, 1 medium, 2 large, 3 boulder (see radius_classes.h)
};

struct FrameSegment {
  double ax, ay, bx, by;     // end points, m
  double fx = 0, fy = 0;     // force on the element, N/m
};

struct FrameSnapshot {
  double time = 0;  // s
  std::vector<FrameDisk> disks;
  std::vector<FrameSegment> segments;
};

}  // namespace debrisbox
