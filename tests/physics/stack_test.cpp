// Verification 3: a vertical stack of N equal disks at rest on a floor. The j-th contact from the top
// carries the weight of j disks, so its overlap is j m g / Kn (floor contact included, same Kn).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "physics_fixture.h"

namespace debrisbox {
namespace {

TEST(Stack, OverlapOfEachContactIsItsLoadOverKn) {
  constexpr int kN = 10;
  constexpr double kR = 0.3, kKn = 9e6, kG = 9.81;
  const double m = 2500.0 * M_PI * kR * kR;
  // Start just apart (a listed scene may not overlap) and let gravity load and damping settle the stack.
  std::string list;
  for (int k = 0; k < kN; ++k) {
    const double y = kR + 1e-6 + k * (2 * kR + 1e-6);
    char item[96];
    std::snprintf(item, sizeof item, "%s{\"position\": [0, %.9f], \"radius\": 0.3}", k ? "," : "", y);
    list += item;
  }
  const std::string json = R"({
    "particles": {"list": [)" + list + R"(]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 10}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.05}},
    "damping": {"translational": 3e4, "rotational": 0},
    "time": {"dt": 2.5e-4, "end": 10, "output_interval": 0.1}})";
  auto sim = testing::make_simulation(json);
  while (sim->time() < 4.0) sim->step();
  const ParticleState& s = sim->state();
  for (int j = 1; j <= kN; ++j) {
    const int upper = kN - j;  // particle index above the j-th contact from the top
    const double overlap = upper == 0 ? kR - s.y[0] : 2 * kR - (s.y[static_cast<std::size_t>(upper)] -
                                                                 s.y[static_cast<std::size_t>(upper - 1)]);
    const double expected = j * m * kG / kKn;
    EXPECT_NEAR(overlap, expected, 1e-3 * expected) << "contact " << j << " from the top";
  }
}

}  // namespace
}  // namespace debrisbox
