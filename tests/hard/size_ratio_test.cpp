// Hard case 2: a size ratio of 20:1 in one packing, the time step set by the smallest disk. A disk of r = 0.05 m
// (19.6 kg) carries a column of three disks of R = 1 m (7854 kg each, 400 times its mass) on a floor, in a channel
// whose side walls keep the column upright (1 cm clearance: the large disks never touch them). Its two contacts
// carry 3 M g + m g and 3 M g: an overlap of 0.51 of its radius, legitimately deep (below the default watchdog
// limit 0.8), with the stiffest mode of the scene (the small disk between two Kn springs, omega = sqrt(2 Kn / m)
// = 957 rad/s) next to the slowest (the column on it, ~14 rad/s).
// What could go wrong: a step chosen for the large disks (their own limit is 20 times longer) blows the small one
// up; the program's limit uses m_min, the smallest mobile disk (src/app/chain/scene_plan.cpp), so dt here is exactly
// the allowed 0.2 dt_c of the small disk. The column starts at 90 % of its static overlaps ("overlaps": "accept"):
// started apart, the step load overshoots to 0.82 of the small radius and the default watchdog limit stops it.
// Asserted, after 20 s (65 000 steps) of settling under contact damping alone (restitution 0.05):
//  - every overlap equals its static load / Kn within 1e-4 (relative): the discrete equilibrium is exact (at rest
//    the leapfrog applies F = 0, the law's static branch has no dt in it), so the only error is the transient left,
//    bounded through the peak kinetic energy of the last second (below 1e-8 J/m: a deviation below 6e-6);
//  - the measured total energy never rises above its running minimum by more than 0.2 of the peak kinetic energy
//    (the leapfrog's measurement wobble, hard case 1), and the watchdog (default settings) never trips;
//  - the small disk stays trapped: still on the column's axis (|x| < 1 um) and touching both the floor and the
//    disk above it;
//  - not blind: at the step the large disks alone would allow (20 x longer) the watchdog stops the run within two
//    looks, naming the small disk. (allow_unstable_dt is set in both runs so that the scene loads at any dt here;
//    the refusal itself is hard case 1's.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hard_fixture.h"

namespace debrisbox {
namespace {

constexpr double kG = 9.81, kKn = 9e6, kr = 0.05, kR = 1.0;

// Bottom to top: the small disk, then the three large ones, each contact compressed to `fraction` of its static
// overlap (load / Kn), so that the law has to find the equilibrium from a transient of (1 - fraction) of it.
// Starting apart instead, the column's weight comes on as a step load and overshoots to ~1.6 times the static
// overlap: 0.82 of the small radius, which the default watchdog limit 0.8 rightly stops.
std::string column_scene(const std::string& dt, double m, double M, double fraction) {
  const double floor_d = (3 * M + m) * kG / kKn, under = 3 * M * kG / kKn;
  std::vector<hard::Disk> disks{{0.0, kr - fraction * floor_d, kr}};
  double y = disks[0].y + kr + kR - fraction * under;
  for (int k = 0; k < 3; ++k) {
    disks.push_back({0.0, y, kR});
    y += 2 * kR - fraction * (2 - k) * M * kG / kKn;
  }
  const std::string wall = std::to_string(kR + 0.01);
  return R"({"name": "size_ratio",
    "particles": {"overlaps": "accept", "list": )" + hard::disk_list(disks) + R"(},
    "geometry": {"walls": [{"name": "channel", "points": [[-)" + wall + R"(, 8], [-)" + wall + R"(, 0], [)" + wall +
         R"(, 0], [)" + wall + R"(, 8]], "element_length": 0.5}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.05},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.05}},
    "time": {"dt": )" + dt + R"(, "end": 30, "output_interval": 0.05, "allow_unstable_dt": true}})";
}

TEST(HardSizeRatio, ASmallDiskUnderThreeLargeOnesCarriesThemAtTheStaticOverlaps) {
  const double m = 2500.0 * M_PI * kr * kr, M = 2500.0 * M_PI * kR * kR;
  const Scene probe = load_scene_text(column_scene("1e-4", m, M, 0.9), "size_ratio.json");
  const ParticleState s0 = initial_state(probe);
  ASSERT_EQ(s0.mass[0], m);
  ASSERT_EQ(s0.mass[1], M);
  ASSERT_NEAR(M / m, 400.0, 1e-9);  // (R / r)^2
  // The program's limit (plan_scene): m_min is the small disk's.
  const StepLimit limit = step_limit(ModelTerms::from_scene(probe), m);
  char dt[64];
  std::snprintf(dt, sizeof dt, "%.17g", limit.allowed());
  const Scene scene = load_scene_text(column_scene(dt, m, M, 0.9), "size_ratio.json");
  ASSERT_EQ(scene.time.dt, limit.allowed());
  // The large disks alone would allow a step 20 times longer (sqrt of the mass ratio): the small disk sets it.
  EXPECT_NEAR(step_limit(ModelTerms::from_scene(probe), M).allowed() / limit.allowed(), 20.0, 1e-9);

  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  const ParticleState& s = sim->state();
  hard::Looks looks(*sim, scene, hard::wide_domain(), limit.critical);
  ASSERT_TRUE(looks.look(*sim));
  double lowest = hard::total_energy(*sim), worst_rise = 0.0, peak_kinetic = 0.0, late_kinetic = 0.0;
  const auto steps = static_cast<std::int64_t>(std::llround(20.0 / scene.time.dt));
  const auto last_second = static_cast<std::int64_t>(std::llround(1.0 / scene.time.dt));
  for (std::int64_t k = 0; k < steps; ++k) {
    sim->step();
    const double e = hard::total_energy(*sim), kinetic = hard::kinetic_energy(*sim);
    worst_rise = std::max(worst_rise, e - lowest);
    lowest = std::min(lowest, e);
    peak_kinetic = std::max(peak_kinetic, kinetic);
    if (k >= steps - last_second) late_kinetic = std::max(late_kinetic, kinetic);
    ASSERT_TRUE(looks.after_step(*sim)) << looks.trip()->message;
  }
  EXPECT_LE(worst_rise, 0.2 * peak_kinetic) << "the total energy rose";

  // The transient left: over the last second (two periods of the slowest mode, the column on the small disk at
  // ~14 rad/s) every mode passes through its equilibrium, so the peak kinetic energy then bounds the energy E still
  // oscillating, and any one contact's overlap deviates from its static value by at most sqrt(2 E / Kn). With
  // E < 1e-8 J/m that is 5e-8 m, 6e-6 of the smallest expected overlap (M g / Kn = 8.6 mm): the 1e-4 tolerance
  // below holds with a margin of 16 for the leapfrog's O(dt) bias in the measured kinetic energy.
  EXPECT_LT(late_kinetic, 1e-8) << "not settled: the overlaps below would still carry a transient";

  const double floor_overlap = kr - s.y[0];
  const double under = kr + kR - (s.y[1] - s.y[0]);
  const double middle = 2 * kR - (s.y[2] - s.y[1]);
  const double top = 2 * kR - (s.y[3] - s.y[2]);
  EXPECT_NEAR(floor_overlap, (3 * M + m) * kG / kKn, 1e-4 * (3 * M + m) * kG / kKn);
  EXPECT_NEAR(under, 3 * M * kG / kKn, 1e-4 * 3 * M * kG / kKn);
  EXPECT_NEAR(middle, 2 * M * kG / kKn, 1e-4 * 2 * M * kG / kKn);
  EXPECT_NEAR(top, M * kG / kKn, 1e-4 * M * kG / kKn);
  EXPECT_GT(under / kr, 0.5) << "the case is the deep one: 0.51 of the small radius";

  // Trapped: on the axis, between the floor and the column, and the watchdog saw nothing all along.
  EXPECT_LT(std::abs(s.x[0]), 1e-6);
  EXPECT_GT(floor_overlap, 0.0);
  EXPECT_GT(under, 0.0);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_LT(std::abs(s.x[i]), 1e-6) << "large disk " << i;
  EXPECT_FALSE(looks.trip());
}

TEST(HardSizeRatio, TheStepOfTheLargeDisksBlowsTheSmallOneUp) {
  // The same column at the step the large disks alone would allow (20 x the small disk's, 4 x its critical step):
  // what the refusal (which takes m_min) prevents. The watchdog stops it within its first looks.
  const double m = 2500.0 * M_PI * kr * kr, M = 2500.0 * M_PI * kR * kR;
  const Scene probe = load_scene_text(column_scene("1e-4", m, M, 0.9), "size_ratio.json");
  char dt[64];
  std::snprintf(dt, sizeof dt, "%.17g", step_limit(ModelTerms::from_scene(probe), M).allowed());
  const Scene scene = load_scene_text(column_scene(dt, m, M, 0.9), "size_ratio.json");
  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  hard::Looks looks(*sim, scene, hard::wide_domain(), step_limit(ModelTerms::from_scene(probe), m).critical);
  ASSERT_TRUE(looks.look(*sim));
  while (sim->steps() < 1000 && looks.after_step(*sim)) sim->step();
  ASSERT_TRUE(looks.trip()) << "ran 1000 steps at 4 x the small disk's critical step without a trip";
  EXPECT_LE(sim->steps(), 100);
  EXPECT_EQ(looks.trip()->particle, 0) << looks.trip()->message;
}

}  // namespace
}  // namespace debrisbox
