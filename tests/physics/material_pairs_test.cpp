// Laws per pair of materials (contact.pairs) against the closed forms of the single law: every contact takes the
// law of the two materials it joins, and only that contact.
//   Disks of several materials thrown side by side at a bed of fixed disks each rebound with the clipped
//   restitution of their own pair's e, Kn and the disk's mass (a fixed partner is infinitely heavy), over their
//   own contact time (physics_fixture.h: clipped_impact); a disk without a material takes the default class.
//   A rubber disk on a rock wall takes the pair's law; a plain disk on the same wall, and a rubber disk on a wall
//   without a material, take the default particle-wall class.
//   Rolling resistance of a pair only: a rubber disk rolling on a rock wall stops where the closed form of
//   tests/physics/rolling_test.cpp says, a plain disk on it rolls on; a spin on a fixed disk decays at the pair's
//   mu_r g / r, beside one whose pair has none.
//   The demo scenes/demos/restitution_ladder.json raises each disk to its own pair's height.
// Gravity is off for the impacts, so that the contact is the whole force (the closed form has no gravity).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/line_fit.h"
#include "physics_fixture.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

constexpr double kR = 0.3, kDensity = 2500.0, kG = 9.81, kV0 = 0.5;
const double kMass = kDensity * M_PI * kR * kR;

// Each disk's rebound ratio and how long its velocity kept changing, disks thrown at -kV0 along y in zero
// gravity; `bed_top` is the height its centre leaves contact at (plus a margin).
struct Rebound {
  double restitution = 0.0, duration = 0.0;
};

std::vector<Rebound> rebounds(Simulation& sim, const std::vector<std::size_t>& disks, double leave_y, double dt) {
  const ParticleState& s = sim.state();
  std::vector<Rebound> out(disks.size());
  std::vector<int> force_steps(disks.size(), 0);
  std::vector<double> v_prev(disks.size(), -kV0);
  for (int k = 0; k < 400000; ++k) {
    sim.step();
    bool all_left = true;
    for (std::size_t d = 0; d < disks.size(); ++d) {
      const double v = s.vy[disks[d]];
      if (v != v_prev[d]) ++force_steps[d];
      v_prev[d] = v;
      all_left = all_left && force_steps[d] > 0 && s.y[disks[d]] > leave_y;
    }
    if (all_left) break;
  }
  for (std::size_t d = 0; d < disks.size(); ++d) out[d] = {std::abs(v_prev[d] / kV0), force_steps[d] * dt};
  return out;
}

void expect_clipped(const Rebound& got, double e, double kn, const std::string& what) {
  const testing::ClippedImpact want = testing::clipped_impact(e, kn, kMass);
  EXPECT_NEAR(got.restitution, want.restitution, 0.01 * want.restitution) << what;
  EXPECT_NEAR(got.duration, want.duration, 0.02 * want.duration) << what;
}

TEST(MaterialPairs, DisksOfEachMaterialReboundFromABedWithTheirOwnPairsRestitution) {
  // Lively (e 0.9, Kn 9e6) and dull (e 0.3, Kn 2e6) against rock; a disk without a material gets the default
  // class (e 0.5, Kn 5e6). dt: a 4000th of the stiffest contact's half period.
  const double dt = M_PI * std::sqrt(kMass / 9e6) / 4000.0;
  char json[4096];
  std::snprintf(json, sizeof json, R"({
    "gravity": [0, 0],
    "particles": {"list": [
      {"position": [0, 0], "radius": %g, "fixed": true, "material": "rock"},
      {"position": [2, 0], "radius": %g, "fixed": true, "material": "rock"},
      {"position": [4, 0], "radius": %g, "fixed": true, "material": "rock"},
      {"position": [0, 0.605], "radius": %g, "velocity": [0, %g], "material": "lively"},
      {"position": [2, 0.605], "radius": %g, "velocity": [0, %g], "material": "dull"},
      {"position": [4, 0.605], "radius": %g, "velocity": [0, %g]}]},
    "contact": {"particle_particle": {"kn": 5e6, "ks": 2e6, "mu": 0.3, "restitution": 0.5},
                "materials": ["lively", "dull", "rock"],
                "pairs": [{"materials": ["lively", "rock"], "kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.9},
                          {"materials": ["rock", "dull"], "kn": 2e6, "ks": 7e5, "mu": 0.3, "restitution": 0.3}]},
    "time": {"dt": %.17g, "end": 1, "output_interval": 0.01}})",
                kR, kR, kR, kR, -kV0, kR, -kV0, kR, -kV0, dt);
  auto sim = testing::make_simulation(json);
  const std::vector<Rebound> r = rebounds(*sim, {3, 4, 5}, 2.0 * kR + 0.01, dt);
  expect_clipped(r[0], 0.9, 9e6, "lively on rock");
  expect_clipped(r[1], 0.3, 2e6, "dull on rock");
  expect_clipped(r[2], 0.5, 5e6, "no material on rock: the default class");
}

TEST(MaterialPairs, APairOfADiskAndAWallMaterialActsOnlyWhereBothMeet) {
  // Rubber on rock: e 0.8, Kn 4e6. The default particle-wall class (e 0.2, Kn 9e6) for a plain disk on rock and
  // for rubber on a wall of no material.
  const double dt = M_PI * std::sqrt(kMass / 9e6) / 4000.0;
  char json[4096];
  std::snprintf(json, sizeof json, R"({
    "gravity": [0, 0],
    "particles": {"list": [
      {"position": [0.5, 0.305], "radius": %g, "velocity": [0, %g], "material": "rubber"},
      {"position": [2.5, 0.305], "radius": %g, "velocity": [0, %g]},
      {"position": [5.5, 0.305], "radius": %g, "velocity": [0, %g], "material": "rubber"}]},
    "geometry": {"walls": [{"name": "rock", "points": [[-1, 0], [4, 0]], "material": "rock"},
                           {"name": "steel", "points": [[4, 0], [8, 0]]}]},
    "contact": {"particle_particle": {"kn": 5e6, "ks": 2e6, "mu": 0.3, "restitution": 0.5},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.2},
                "materials": ["rubber", "rock"],
                "pairs": [{"materials": ["rubber", "rock"], "kn": 4e6, "ks": 1e6, "mu": 0.9, "restitution": 0.8}]},
    "time": {"dt": %.17g, "end": 1, "output_interval": 0.01}})",
                kR, -kV0, kR, -kV0, kR, -kV0, dt);
  auto sim = testing::make_simulation(json);
  const std::vector<Rebound> r = rebounds(*sim, {0, 1, 2}, kR + 0.01, dt);
  expect_clipped(r[0], 0.8, 4e6, "rubber on rock: the pair");
  expect_clipped(r[1], 0.2, 9e6, "plain disk on rock: the default class");
  expect_clipped(r[2], 0.2, 9e6, "rubber on a wall of no material: the default class");
}

// The lever at the static overlap of the pair's Kn and the rolling deceleration of tests/physics/rolling_test.cpp:
// a = -mu_r (r / l) g / (1 + I / (m l^2)).
double rolling_deceleration(double kn, double mu_r) {
  const double lever = kR - 0.5 * kMass * kG / kn;
  const double inertia = 0.5 * kMass * kR * kR;
  return -mu_r * (kR / lever) * kG / (1.0 + inertia / (kMass * lever * lever));
}

TEST(MaterialPairs, RollingResistanceOfAPairActsOnItsContactsOnly) {
  // Rubber rolls on a rock floor with the pair's mu_r = 0.1; a plain disk on the same floor has the default
  // class, without rolling resistance. Both start rolling at 2 m/s from rest at their static overlaps.
  const double v0 = 2.0, mu_r = 0.1, kn = 9e6, dt = 1e-4;
  const double overlap = kMass * kG / kn, lever = kR - 0.5 * overlap;
  char json[4096];
  std::snprintf(json, sizeof json, R"({
    "particles": {"list": [
      {"position": [2, %.17g], "radius": %g, "velocity": [%g, 0], "angular_velocity": %.17g, "material": "rubber"},
      {"position": [30, %.17g], "radius": %g, "velocity": [%g, 0], "angular_velocity": %.17g}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-10, 0], [60, 0]], "element_length": 1000,
                            "material": "rock"}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.05},
                "particle_wall": {"kn": %g, "ks": 3e6, "mu": 0.5, "restitution": 0.05},
                "materials": ["rubber", "rock"],
                "pairs": [{"materials": ["rock", "rubber"], "kn": %g, "ks": 3e6, "mu": 0.5, "restitution": 0.05,
                           "rolling_resistance": %g}]},
    "time": {"dt": %g, "end": 10, "output_interval": 0.01}})",
                kR - overlap, kR, v0, -v0 / lever, kR - overlap, kR, v0, -v0 / lever, kn, kn, mu_r, dt);
  auto sim = testing::make_simulation(json);
  std::vector<double> t, rubber, plain;
  while (sim->time() < 1.5 - 1e-9) {
    sim->step();
    if (sim->time() < 0.2) continue;
    t.push_back(sim->time());
    rubber.push_back(sim->state().vx[0]);
    plain.push_back(sim->state().vx[1]);
  }
  const double want = rolling_deceleration(kn, mu_r);
  EXPECT_NEAR(fit_line(t, rubber).slope, want, 0.01 * std::abs(want));
  EXPECT_NEAR(fit_line(t, plain).slope, 0.0, 0.01 * std::abs(want));
  const double x0 = 2.0;
  while (sim->time() < 6.0) sim->step();  // rubber stops at v0 / |a| = 3.1 s
  const double stop = v0 * v0 / (2.0 * std::abs(want));
  EXPECT_NEAR(sim->state().x[0] - x0, stop, 0.01 * stop);
  EXPECT_NEAR(sim->state().vx[1], v0, 0.01 * v0);  // the plain disk rolls on
}

TEST(MaterialPairs, ASpinOnAFixedDiskDecaysAtItsPairsRollingResistanceOnly) {
  // Two disks balanced on fixed disks, spinning, with neither friction nor a tangential spring: on "felt" the
  // pair's mu_r = 0.2 decelerates the spin at mu_r (r/2) m g / I = mu_r g / r; on "glass" (the default class) it
  // keeps spinning.
  const double mu_r = 0.2, w0 = 3.0, dt = 1e-4, kn = 9e6;
  char json[4096];
  std::snprintf(json, sizeof json, R"({
    "particles": {"list": [
      {"position": [0, 0], "radius": %g, "fixed": true, "material": "felt"},
      {"position": [0, %.17g], "radius": %g, "angular_velocity": %g, "material": "felt"},
      {"position": [3, 0], "radius": %g, "fixed": true, "material": "glass"},
      {"position": [3, %.17g], "radius": %g, "angular_velocity": %g, "material": "glass"}]},
    "contact": {"particle_particle": {"kn": %g, "ks": 0, "mu": 0, "eta_n": 1e5, "eta_s": 0},
                "materials": ["felt", "glass"],
                "pairs": [{"materials": ["felt", "felt"], "kn": %g, "ks": 0, "mu": 0, "eta_n": 1e5, "eta_s": 0,
                           "rolling_resistance": %g}]},
    "time": {"dt": %g, "end": 10, "output_interval": 0.01}})",
                kR, 2.0 * kR, kR, w0, kR, 2.0 * kR, kR, w0, kn, kn, mu_r, dt);
  auto sim = testing::make_simulation(json);
  const double alpha = mu_r * kG / kR;
  std::vector<double> t, felt, glass;
  while (sim->time() < 0.8 * w0 / alpha) {
    sim->step();
    if (sim->time() < 0.05) continue;
    t.push_back(sim->time());
    felt.push_back(sim->state().omega[1]);
    glass.push_back(sim->state().omega[3]);
  }
  EXPECT_NEAR(-fit_line(t, felt).slope, alpha, 0.005 * alpha);
  EXPECT_NEAR(fit_line(t, glass).slope, 0.0, 0.005 * alpha);
  EXPECT_EQ(sim->state().omega[3], w0);  // nothing acts on its spin at all
}

}  // namespace
}  // namespace debrisbox
