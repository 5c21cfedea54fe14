// Synthetic particle states shared by the analysis tests (tests/unit/analysis/): states whose answers
// are known by construction.
#pragma once

#include <cmath>

#include "common/vec2.h"
#include "model/bed_geometry.h"
#include "model/particle_state.h"

namespace debrisbox::analysis_fixtures {

inline constexpr double kPi = 3.14159265358979323846;

// Appends a disk of density 2500 and returns its id.
inline int add(ParticleState& s, double x, double y, double r, Vec2d v = {}, bool fixed = false) {
  const std::size_t i = s.size();
  s.resize(i + 1);
  s.x[i] = x;
  s.y[i] = y;
  s.radius[i] = r;
  s.vx[i] = v.x;
  s.vy[i] = v.y;
  s.fixed[i] = fixed ? 1 : 0;
  s.set_mass_properties(i, 2500.0);
  return static_cast<int>(i);
}

// A 30-degree slope running down to the right: d along it, n its upward normal.
inline const Vec2d kSlopeD{std::cos(kPi / 6), -std::sin(kPi / 6)};
inline const Vec2d kSlopeN{std::sin(kPi / 6), std::cos(kPi / 6)};

inline Vec2d on_slope(double s, double z) {
  return {s * kSlopeD.x + z * kSlopeN.x, s * kSlopeD.y + z * kSlopeN.y};
}

// 20 x 5 touching disks of radius 0.5 on the bed y = 0, occupying [0, 20] x [0, 5].
inline ParticleState block() {
  ParticleState s;
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 20; ++i) add(s, 0.5 + i, 0.5 + j, 0.5, {0.1, 0});
  }
  return s;
}

inline Bed plain() { return Bed({{-1000, 0}, {1000, 0}}); }

}  // namespace debrisbox::analysis_fixtures
