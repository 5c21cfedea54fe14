#include "render/radius_classes.h"

#include "common/format.h"

namespace debrisbox {
namespace {

// Radii as people write them: "0.5", "0.75", "1.5" (no trailing zeros).
std::string metres(double r) { return format_double(r, "%g") + " m"; }

}  // namespace

int RadiusClasses::classify(double r) const {
  // A relative tolerance so that a boulder generated with exactly boulder_radius is always a boulder.
  if (boulder_radius > 0 && r >= boulder_radius * (1 - 1e-9)) {
    return static_cast<int>(upper.size()) + 1;
  }
  int c = 0;
  while (c < static_cast<int>(upper.size()) && r >= upper[static_cast<std::size_t>(c)]) {
    ++c;
  }
  return c;
}

std::vector<std::string> RadiusClasses::labels() const {
  std::vector<std::string> out;
  if (upper.empty()) {
    out.push_back("disks");
  } else {
    out.push_back("r < " + metres(upper.front()));
    for (std::size_t i = 1; i < upper.size(); ++i) {
      out.push_back(metres(upper[i - 1]) + " \u2264 r < " + metres(upper[i]));
    }
    out.push_back("r \u2265 " + metres(upper.back()));
  }
  out.push_back(boulder_radius > 0 ? "boulder (r = " + metres(boulder_radius) + ")" : "boulder");
  return out;
}

}  // namespace debrisbox
