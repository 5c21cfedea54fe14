// How a disk's radius maps to the colour class the renderer draws (io/states/frame_snapshot.h's radius_class), and the
// legend label of each class. The defaults are the paper's drag classes (r < 0.5 m, 0.5-0.75 m, > 0.75 m)
// plus the boulders, so the frames read like the paper's figures.
#pragma once

#include <string>
#include <vector>

namespace debrisbox {

struct RadiusClasses {
  // Upper radius bound (m, exclusive) of each class but the last non-boulder one, ascending.
  std::vector<double> upper = {0.5, 0.75};
  // Disks at least this big are boulders (the last class, index upper.size() + 1); 0: no boulder class.
  double boulder_radius = 0;

  // The class index of a disk of radius r (m).
  int classify(double r) const;
  // One legend label per class, e.g. "r < 0.5 m", "0.5 m ≤ r < 0.75 m", "r ≥ 0.75 m", "boulder (r = 1.5 m)".
  std::vector<std::string> labels() const;
};

}  // namespace debrisbox
