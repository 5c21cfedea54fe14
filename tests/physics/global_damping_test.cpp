// Global damping (paper eqs. 1-2) in its two forms, on a grain and a boulder falling freely side by side. Flat (the
// same C for every disk): the terminal speed is m g / C, in proportion to the mass. Cundall's mass-proportional form
// (C m): every disk reaches g / alpha. The implicit update reaches the closed form's terminal speed to rounding,
// and the approach v(t) = v_inf (1 - exp(-t / tau)) within O(dt^2); the energy ledger closes to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/scene_error.h"
#include "physics_fixture.h"

namespace debrisbox {
namespace {

constexpr double kG = 9.81, kDensity = 2500.0;

std::string falling_pair(const std::string& damping) {
  return R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.15}, {"position": [5, 0], "radius": 1.5}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.5}},
    "damping": )" + damping + R"(,
    "time": {"dt": 1e-3, "end": 100, "output_interval": 1}})";
}

double mass(double r) { return kDensity * M_PI * r * r; }

TEST(GlobalDamping, FlatDampingHoldsEachDiskToItsOwnTerminalSpeed) {
  const double c = 2e3;
  auto sim = testing::make_simulation(falling_pair(R"({"translational": 2e3, "rotational": 0})"));
  const double tau_grain = mass(0.15) / c;  // 0.088 s; the boulder's is 100 times longer
  while (sim->time() < 20 * tau_grain) sim->step();
  const ParticleState& s = sim->state();
  const double grain = mass(0.15) * kG / c;  // 0.87 m/s
  EXPECT_NEAR(-s.vy[0], grain, 1e-6 * grain);
  // The boulder, 100 times heavier, is still far from its own 87 m/s: v = v_inf (1 - exp(-t / tau)).
  const double t = sim->time() - 0.5e-3, tau = mass(1.5) / c, v_inf = mass(1.5) * kG / c;
  EXPECT_NEAR(-s.vy[1], v_inf * (1 - std::exp(-t / tau)), 1e-4 * v_inf);
}

TEST(GlobalDamping, MassProportionalDampingHoldsEveryDiskToOneTerminalSpeed) {
  const double alpha = 4.0;  // 1/s
  auto sim = testing::make_simulation(falling_pair(R"({"form": "mass_proportional", "translational": 4, "rotational": 4})"));
  sim->begin_ledger();
  while (sim->time() < 12 / alpha) sim->step();
  const ParticleState& s = sim->state();
  const double v_inf = kG / alpha;  // 2.45 m/s for both
  std::printf("mass-proportional: grain %.9f boulder %.9f, g / alpha %.9f m/s\n", -s.vy[0], -s.vy[1], v_inf);
  EXPECT_NEAR(-s.vy[0], v_inf * (1 - std::exp(-12.0)), 1e-5 * v_inf);
  EXPECT_DOUBLE_EQ(s.vy[0], s.vy[1]);
  const EnergyLedger l = sim->ledger();
  const double kinetic = sim->measure_energy().kinetic;
  EXPECT_GT(l.global_damping, 0.5 * l.work_done());
  EXPECT_LT(std::abs(l.residual(kinetic, 0.0)), 1e-12 * l.work_done());
}

TEST(GlobalDamping, AnUnknownFormIsRefusedNamingIt) {
  try {
    testing::make_simulation(falling_pair(R"({"form": "by_mass", "translational": 4})"));
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/damping/form: expected \"flat\" or \"mass_proportional\", found \"by_mass\""),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace debrisbox
