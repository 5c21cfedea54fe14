// Hard case 9: a deep stack. 200 equal disks (r = 0.3 m, 707 kg) in a vertical column on a floor, in a channel 2 mm
// wider than a diameter (the side walls never touch them), with Table 1's Kn = 9e6 N/m. The j-th contact from the
// top carries the weight of j disks, so its overlap is j m g / Kn: 7.7e-4 m at the top, 0.154 m = 0.514 r at the
// floor, a legitimately deep overlap (the default watchdog limit is 0.8) and a stack 15.5 m shorter than its
// disks' diameters add up to. tests/physics/stack_test.cpp checks 10 disks; 200 make the slowest mode slow
// (omega_1 = sqrt(Kn/m) pi / (2N + 1) = 0.88 rad/s, a period of 7.1 s), so the settling is damped for it: global
// damping C = 2 m omega_1 = 1250 N s/m (critical for that mode; the faster modes are damped by the contacts'
// restitution 0.3). Started 1 um apart, the stack loads without overshoot (the bottom overlap never exceeds its
// static value by more than 1e-4).
// Asserted:
//  - after 40 s the overlap of every contact (199 pairs and the floor) equals j m g / Kn within 1e-5 (relative).
//    The discrete equilibrium is exact; what is left is the transient, whose energy E is bounded by the peak kinetic
//    energy over the last 7.5 s (a period of the slowest mode), asserted below 1e-12 J/m: any one contact is then
//    within sqrt(2 E / Kn) = 4.7e-10 m of its static overlap, 6e-7 of the smallest (the top's);
//  - the watchdog (default settings, looking every 50 steps from the start) never trips, and the deepest overlap it
//    measures is the floor contact's, 0.514 of the radius, attributed to the bottom disk #0;
//  - not blind: with /watchdog/max_overlap_ratio 0.5, just below that overlap, it stops the run at the bottom disk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hard_fixture.h"

namespace debrisbox {
namespace {

constexpr int kN = 200;
constexpr double kR = 0.3, kKn = 9e6, kG = 9.81;

std::string stack_scene(const std::string& watchdog) {
  std::vector<hard::Disk> disks;
  for (int k = 0; k < kN; ++k) disks.push_back({0.0, kR + 1e-6 + k * (2 * kR + 1e-6), kR});
  return R"({"name": "deep_stack",
    "particles": {"list": )" + hard::disk_list(disks) + R"(},
    "geometry": {"walls": [{"name": "channel", "points": [[-0.301, 130], [-0.301, 0], [0.301, 0], [0.301, 130]]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.3}},
    "damping": {"translational": 1250, "rotational": 0},
    "watchdog": )" + watchdog + R"(,
    "time": {"dt": 1e-3, "end": 100, "output_interval": 0.05}})";
}

// Overlap of the j-th contact from the top (j = kN: the floor's).
double overlap_from_top(const ParticleState& s, int j) {
  const auto upper = static_cast<std::size_t>(kN - j);
  return upper == 0 ? kR - s.y[0] : 2 * kR - (s.y[upper] - s.y[upper - 1]);
}

TEST(HardDeepStack, TwoHundredDisksSettleToTheirLoadsWithoutTrippingTheWatchdog) {
  const Scene scene = load_scene_text(stack_scene("{}"), "deep_stack.json");
  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  const ParticleState& s = sim->state();
  const double m = s.mass[0];
  const double bottom = kN * m * kG / kKn;
  hard::Looks looks(*sim, scene, hard::wide_domain(), 1.0);
  ASSERT_TRUE(looks.look(*sim));
  double deepest = 0.0, late_kinetic = 0.0;
  for (int k = 1; k <= 40000; ++k) {
    sim->step();
    ASSERT_TRUE(looks.after_step(*sim)) << looks.trip()->message;
    deepest = std::max(deepest, overlap_from_top(s, kN));
    if (k > 32500) late_kinetic = std::max(late_kinetic, hard::kinetic_energy(*sim));
  }
  EXPECT_LT(deepest, bottom * (1 + 1e-4)) << "the stack loads without overshoot";
  ASSERT_LT(late_kinetic, 1e-12) << "J/m: not settled, the overlaps would still carry a transient";
  for (int j = 1; j <= kN; ++j) {
    const double expected = j * m * kG / kKn;
    EXPECT_NEAR(overlap_from_top(s, j), expected, 1e-5 * expected) << "contact " << j << " from the top";
  }
  const ContactMeasure c = sim->measure_contacts();
  EXPECT_NEAR(c.max_overlap_ratio, bottom / kR, 1e-5 * bottom / kR);
  EXPECT_GT(c.max_overlap_ratio, 0.5);
  EXPECT_EQ(c.max_overlap_particle, 0);
  for (std::size_t i = 0; i < s.size(); ++i) ASSERT_EQ(s.x[i], 0.0) << "disk " << i << " left the column";
}

TEST(HardDeepStack, AWatchdogLimitJustBelowTheFloorOverlapStopsAtTheBottomDisk) {
  const Scene scene = load_scene_text(stack_scene(R"({"max_overlap_ratio": 0.5})"), "deep_stack.json");
  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  hard::Looks looks(*sim, scene, hard::wide_domain(), 1.0);
  ASSERT_TRUE(looks.look(*sim));
  while (sim->steps() < 40000 && looks.after_step(*sim)) sim->step();
  ASSERT_TRUE(looks.trip()) << "the floor overlap (0.514 r) passed the limit 0.5 unseen";
  EXPECT_EQ(looks.trip()->reason, "overlap");
  EXPECT_EQ(looks.trip()->particle, 0);
  EXPECT_GT(kR - sim->state().y[0], 0.5 * kR);
}

}  // namespace
}  // namespace debrisbox
