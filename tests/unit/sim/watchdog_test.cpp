// The stability watchdog (src/sim/watchdog.h): each of its three triggers on a small simulation, at the
// threshold and on either side of it, what its message says (which particle, where, when, what to change),
// silence on a quiet state, rebase() after a removal and the memory()/restore() round trip of checkpoints.
#include "sim/watchdog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "app/chain/scene_plan.h"
#include "common/format.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"

namespace debrisbox {
namespace {

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\n    does not contain \"" << part << "\"";
}
#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(contains((text), (part)))

constexpr double kG = 9.81;
constexpr double kCritical = 0.0123;  // what the watchdog is told the critical step is

// Two disks at rest 1 m above a floor, apart: #0 (r = 0.1 m) at (0, 1), #1 (r = 0.2 m) at (1, 1).
Scene two_disks() {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}, {"position": [1, 1], "radius": 0.2}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 10}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-3, "end": 10}})",
                         "watch.json");
}

// A simulation of `state` at t = 2 + 500 * 1e-3 = 2.5 s.
std::unique_ptr<Simulation> at_2_5(const Scene& scene, const ParticleState& state) {
  return make_simulation(scene, state, 2.0, 500);
}

// The energy scale's floor: a millimetre's fall of every mobile disk.
double floor_energy(const ParticleState& s) { return (s.mass[0] + s.mass[1]) * kG * 1e-3; }

TEST(Watchdog, DueEveryCheckEverySteps) {
  const Watchdog w(two_disks().watchdog, kCritical);
  EXPECT_EQ(two_disks().watchdog.check_every, 50);
  EXPECT_TRUE(w.due(0));
  EXPECT_FALSE(w.due(49));
  EXPECT_TRUE(w.due(50));
  EXPECT_TRUE(w.due(5000));
}

TEST(Watchdog, QuietStateNeverTrips) {
  const Scene scene = two_disks();
  Watchdog w(scene.watchdog, kCritical);
  const auto sim = at_2_5(scene, initial_state(scene));
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(w.check(*sim).has_value()) << k;
  // A disk resting on the floor (overlap m g / Kn = 0.77 mm, 0.8 % of its radius) and a moving one: the
  // energy only falls from one check to the next.
  ParticleState s = initial_state(scene);
  s.y[0] = 0.1 - s.mass[0] * kG / 1e6;
  s.vx[1] = 3.0;
  Watchdog w2(scene.watchdog, kCritical);
  EXPECT_FALSE(w2.check(*at_2_5(scene, s)).has_value());
  s.vx[1] = 2.9;
  EXPECT_FALSE(w2.check(*at_2_5(scene, s)).has_value());
}

TEST(Watchdog, NonFiniteStateNamesTheParticleWhereAndWhen) {
  const Scene scene = two_disks();
  ParticleState s = initial_state(scene);
  s.vx[1] = std::numeric_limits<double>::quiet_NaN();
  Watchdog w(scene.watchdog, kCritical);
  const auto trip = w.check(*at_2_5(scene, s));
  ASSERT_TRUE(trip.has_value());
  EXPECT_EQ(trip->reason, "non-finite state");
  EXPECT_EQ(trip->particle, 1);
  EXPECT_EQ(trip->x, 1.0);
  EXPECT_EQ(trip->y, 1.0);
  EXPECT_DOUBLE_EQ(trip->time, 2.5);
  EXPECT_CONTAINS(trip->message, "watchdog: non-finite position or velocity of particle #1 at (1, 1) m, t = 2.5 s");
  EXPECT_CONTAINS(trip->message, "reduce /time/dt (now 0.001 s, critical 0.0123 s)");

  // An infinite spin counts too; the first bad particle is named.
  ParticleState spin = initial_state(scene);
  spin.omega[0] = std::numeric_limits<double>::infinity();
  spin.vy[1] = std::numeric_limits<double>::quiet_NaN();
  const auto t2 = Watchdog(scene.watchdog, kCritical).check(*at_2_5(scene, spin));
  ASSERT_TRUE(t2.has_value());
  EXPECT_EQ(t2->particle, 0);
  EXPECT_CONTAINS(t2->message, "particle #0 at (0, 1) m");

  // A removed particle's values are nobody's concern.
  ParticleState gone = initial_state(scene);
  gone.vx[1] = std::numeric_limits<double>::quiet_NaN();
  gone.alive[1] = 0;
  EXPECT_FALSE(Watchdog(scene.watchdog, kCritical).check(*at_2_5(scene, gone)).has_value());
}

TEST(Watchdog, OverlapAboveTheLimitNamesTheSmallerDisk) {
  const Scene scene = two_disks();
  ASSERT_EQ(scene.watchdog.max_overlap_ratio, 0.8);
  // #0 (r = 0.1) and #1 (r = 0.2) 0.215 m apart: overlap 0.085 m = 0.85 of the smaller radius.
  ParticleState s = initial_state(scene);
  s.x[1] = 0.215;
  const auto trip = Watchdog(scene.watchdog, kCritical).check(*at_2_5(scene, s));
  ASSERT_TRUE(trip.has_value());
  EXPECT_EQ(trip->reason, "overlap");
  EXPECT_EQ(trip->particle, 0);
  EXPECT_CONTAINS(trip->message, "watchdog: overlap of 0.85 of the radius (limit 0.8, /watchdog/max_overlap_ratio)");
  EXPECT_CONTAINS(trip->message, "particle #0 at (0, 1) m, t = 2.5 s");
  EXPECT_CONTAINS(trip->message, "raise /contact/.../kn");
  EXPECT_CONTAINS(trip->message, "reduce /time/dt (now 0.001 s, critical 0.0123 s)");
  // 0.225 m apart: 0.75 of the radius, under the limit.
  s.x[1] = 0.225;
  EXPECT_FALSE(Watchdog(scene.watchdog, kCritical).check(*at_2_5(scene, s)).has_value());
  // The smaller disk is named when it is the pair's second one too.
  ParticleState swapped = initial_state(scene);
  std::swap(swapped.radius[0], swapped.radius[1]);
  std::swap(swapped.mass[0], swapped.mass[1]);
  swapped.x[1] = 0.215;
  const auto t2 = Watchdog(scene.watchdog, kCritical).check(*at_2_5(scene, swapped));
  ASSERT_TRUE(t2.has_value());
  EXPECT_EQ(t2->particle, 1);
  EXPECT_CONTAINS(t2->message, "particle #1 at (0.215, 1) m");
}

TEST(Watchdog, OverlapWithAWallCountsAgainstTheDisksRadius) {
  const Scene scene = two_disks();
  ParticleState s = initial_state(scene);
  s.y[0] = 0.01;  // r = 0.1: 0.09 m into the floor, 0.9 of the radius
  const auto trip = Watchdog(scene.watchdog, kCritical).check(*at_2_5(scene, s));
  ASSERT_TRUE(trip.has_value());
  EXPECT_EQ(trip->reason, "overlap");
  EXPECT_EQ(trip->particle, 0);
  EXPECT_CONTAINS(trip->message, "overlap of 0.9 of the radius");
  EXPECT_CONTAINS(trip->message, "particle #0 at (0, 0.01) m");
  s.y[0] = 0.03;  // 0.7
  EXPECT_FALSE(Watchdog(scene.watchdog, kCritical).check(*at_2_5(scene, s)).has_value());
}

TEST(Watchdog, EnergyRiseAboveTheToleranceOfTheFloorScale) {
  const Scene scene = two_disks();
  ASSERT_EQ(scene.watchdog.energy_tolerance, 0.05);
  const ParticleState rest = initial_state(scene);
  // At rest the scale is the floor, a millimetre's fall of both disks: 0.05 of it is the allowed rise.
  const double allowed = 0.05 * floor_energy(rest);
  for (const double f : {0.9, 1.1}) {
    SCOPED_TRACE(f);
    Watchdog w(scene.watchdog, kCritical);
    ASSERT_FALSE(w.check(*at_2_5(scene, rest)).has_value());  // the first check only records
    // Kicked between checks: kinetic energy m v^2 / 2 = f * allowed given to #1.
    ParticleState kicked = rest;
    kicked.vx[1] = std::sqrt(2.0 * f * allowed / rest.mass[1]);
    const auto trip = w.check(*at_2_5(scene, kicked));
    EXPECT_EQ(trip.has_value(), f > 1.0);
    if (trip) {
      EXPECT_EQ(trip->reason, "energy rise");
      EXPECT_EQ(trip->particle, 1);  // the fastest
      EXPECT_CONTAINS(trip->message, "watchdog: total mechanical energy rose by");
      EXPECT_CONTAINS(trip->message, "(5.5 % of its scale, limit 5 %)");
      EXPECT_CONTAINS(trip->message, "fastest is particle #1 at (1, 1) m, t = 2.5 s at ");
      EXPECT_CONTAINS(trip->message, "reduce /time/dt (now 0.001 s, critical 0.0123 s)");
    }
  }
  // The same through the potential: #0 lifted by h with m g h = f * allowed.
  for (const double f : {0.9, 1.1}) {
    SCOPED_TRACE(f);
    Watchdog w(scene.watchdog, kCritical);
    ASSERT_FALSE(w.check(*at_2_5(scene, rest)).has_value());
    ParticleState lifted = rest;
    lifted.y[0] += f * allowed / (rest.mass[0] * kG);
    EXPECT_EQ(w.check(*at_2_5(scene, lifted)).has_value(), f > 1.0);
  }
}

TEST(Watchdog, RiseIsMeasuredFromTheRunningMinimum) {
  const Scene scene = two_disks();
  const ParticleState rest = initial_state(scene);
  const double allowed = 0.05 * floor_energy(rest);
  Watchdog w(scene.watchdog, kCritical);
  ASSERT_FALSE(w.check(*at_2_5(scene, rest)).has_value());
  // #0 falls by 0.5 m (its energy drops by m g 0.5 = 385 J/m, the minimum with it)...
  ParticleState fallen = rest;
  fallen.y[0] -= 0.5;
  ASSERT_FALSE(w.check(*at_2_5(scene, fallen)).has_value());
  EXPECT_NEAR(w.memory().energy_min, (rest.mass[0] * 0.5 + rest.mass[1] * 1.0) * kG, 1e-9);
  // ...then climbs back by 1.1 times the allowed rise: far below where it started, above the minimum.
  ParticleState back = fallen;
  back.y[0] += 1.1 * allowed / (rest.mass[0] * kG);
  EXPECT_TRUE(w.check(*at_2_5(scene, back)).has_value());
}

TEST(Watchdog, EnergyScaleIsTheLargestKineticEnergySeen) {
  const Scene scene = two_disks();
  ParticleState moving = initial_state(scene);
  moving.vx[1] = 2.0;  // 0.5 * 314.16 * 4 = 628 J/m, far above the floor (3.85 J/m)
  const double peak = 0.5 * moving.mass[1] * 4.0;
  for (const double f : {0.9, 1.1}) {
    SCOPED_TRACE(f);
    Watchdog w(scene.watchdog, kCritical);
    ASSERT_FALSE(w.check(*at_2_5(scene, moving)).has_value());
    // Slowed down to rest (the peak stays) and lifted by f * 5 % of the peak.
    ParticleState later = moving;
    later.vx[1] = 0.0;
    later.y[1] += (1.0 + f * 0.05) * peak / (moving.mass[1] * kG);  // the kinetic energy went into height, and more
    EXPECT_EQ(w.check(*at_2_5(scene, later)).has_value(), f > 1.0);
  }
}

TEST(Watchdog, RebaseAfterARemovalStartsTheRunningMinimumAgain) {
  const Scene scene = two_disks();
  ParticleState s = initial_state(scene);
  s.y[1] = -100.0;  // far below the origin: a potential of -m g 100 = -308 kJ/m leaves with it
  auto sim = at_2_5(scene, s);
  Watchdog plain(scene.watchdog, kCritical), rebased(scene.watchdog, kCritical);
  ASSERT_FALSE(plain.check(*sim).has_value());
  ASSERT_FALSE(rebased.check(*sim).has_value());
  ASSERT_EQ(sim->remove_outside({-10, -10}, {10, 10}), 1);
  // Without rebase the lost negative energy looks like a rise.
  const auto trip = plain.check(*sim);
  ASSERT_TRUE(trip.has_value());
  EXPECT_EQ(trip->reason, "energy rise");
  // With it, the minimum starts again from what is left.
  rebased.rebase();
  EXPECT_FALSE(rebased.check(*sim).has_value());
  EXPECT_TRUE(rebased.memory().started);
  EXPECT_NEAR(rebased.memory().energy_min, s.mass[0] * kG * 1.0, 1e-9);
  // ...and a real rise afterwards still trips.
  ParticleState kicked = sim->state();
  kicked.vx[0] = 1.0;
  EXPECT_TRUE(rebased.check(*at_2_5(scene, kicked)).has_value());
}

TEST(Watchdog, MemoryRestoredFromACheckpointContinuesTheEnergyCheck) {
  const Scene scene = two_disks();
  const ParticleState rest = initial_state(scene);
  ParticleState kicked = rest;
  kicked.vx[0] = 0.5;
  Watchdog before(scene.watchdog, kCritical);
  ASSERT_FALSE(before.check(*at_2_5(scene, rest)).has_value());
  const WatchdogMemory m = before.memory();
  EXPECT_TRUE(m.started);
  EXPECT_NEAR(m.energy_min, (rest.mass[0] + rest.mass[1]) * kG * 1.0, 1e-9);
  EXPECT_EQ(m.kinetic_peak, 0.0);

  Watchdog resumed(scene.watchdog, kCritical);
  resumed.restore(m);
  EXPECT_EQ(resumed.memory().started, m.started);
  EXPECT_EQ(resumed.memory().energy_min, m.energy_min);
  EXPECT_EQ(resumed.memory().kinetic_peak, m.kinetic_peak);
  const auto a = before.check(*at_2_5(scene, kicked));
  const auto b = resumed.check(*at_2_5(scene, kicked));
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(a->message, b->message);
  // A watchdog that was not restored only records on its first check: the rise would go unseen.
  EXPECT_FALSE(Watchdog(scene.watchdog, kCritical).check(*at_2_5(scene, kicked)).has_value());
}

// The energy scale comes from the checks already passed, never from the state being judged. The formula before
// (before commit f9f421c) took max(kinetic peak including this state, elastic energy of this state, floor): a
// blow-up that multiplies the kinetic energy by F between two checks then rises by (F - 1) E0 against a scale
// of F E0, a ratio (F - 1) / F < 1 whatever F, so with a tolerance of 1 (100 %) no kinetic blow-up could ever
// trip. With the scale from the passed checks (E0) the same jump is a rise of F - 1 times the scale.
TEST(Watchdog, BlowUpCannotRaiseItsOwnThreshold) {
  Scene scene = two_disks();
  scene.watchdog.energy_tolerance = 1.0;
  ParticleState moving = initial_state(scene);
  moving.vx[1] = 2.0;  // E0 = 628 J/m, far above the floor (3.85 J/m)
  const double e0 = 0.5 * moving.mass[1] * 4.0;
  // Velocities x 10 at the next check: kinetic energy x F = 100, the rise 99 E0. The old scale would be 100 E0
  // (rise 99 % of it, under the 100 % tolerance: passed); the new one is E0 (9900 %: tripped).
  Watchdog w(scene.watchdog, kCritical);
  ASSERT_FALSE(w.check(*at_2_5(scene, moving)).has_value());
  ParticleState blown = moving;
  blown.vx[1] *= 10.0;
  const auto trip = w.check(*at_2_5(scene, blown));
  ASSERT_TRUE(trip.has_value());
  EXPECT_EQ(trip->reason, "energy rise");
  EXPECT_EQ(trip->particle, 1);
  EXPECT_CONTAINS(trip->message, "rose by " + format_double(99.0 * e0, "%.3g") + " J/m (9.9e+03 % of its scale, limit 100 %)");
  // A tripped check leaves the memory as it was: the blow-up is not a peak.
  EXPECT_EQ(w.memory().kinetic_peak, e0);
  // A legitimate slowdown and the same energy again pass (the rise is measured from the running minimum).
  Watchdog calm(scene.watchdog, kCritical);
  ASSERT_FALSE(calm.check(*at_2_5(scene, moving)).has_value());
  ASSERT_FALSE(calm.check(*at_2_5(scene, moving)).has_value());
}

// The same for the elastic energy: the old scale took the elastic energy of the state being judged.
TEST(Watchdog, DeepeningOverlapCannotRaiseItsOwnThreshold) {
  Scene scene = two_disks();
  scene.watchdog.energy_tolerance = 1.0;
  // #0 (r 0.1) and #1 (r 0.2) side by side at rest: overlap 0.01 m (elastic Kn d^2 / 2 = 50 J/m), then 0.05 m
  // (1250 J/m, 0.5 of the smaller radius: below the overlap limit). Rise 1200 J/m: 0.96 of the old scale (the
  // 1250 J/m judged), 24 times the new one (50 J/m, the peak of the passed check).
  ParticleState s = initial_state(scene);
  s.x[1] = 0.29;
  Watchdog w(scene.watchdog, kCritical);
  ASSERT_FALSE(w.check(*at_2_5(scene, s)).has_value());
  EXPECT_NEAR(w.memory().elastic_peak, 50.0, 1e-9);
  s.x[1] = 0.25;
  const auto trip = w.check(*at_2_5(scene, s));
  ASSERT_TRUE(trip.has_value());
  EXPECT_EQ(trip->reason, "energy rise");
  EXPECT_CONTAINS(trip->message, "rose by 1.2e+03 J/m (2.4e+03 % of its scale, limit 100 %)");
}

// The peaks are what a passed check saw, the largest so far; a check that falls back to rest keeps them.
TEST(Watchdog, PeaksAreTheLargestEnergiesOfThePassedChecks) {
  const Scene scene = two_disks();
  ParticleState s = initial_state(scene);
  s.x[1] = 0.29;  // elastic 50 J/m
  s.vx[0] = 1.0;  // kinetic m0 / 2
  const double kinetic = 0.5 * s.mass[0];
  Watchdog w(scene.watchdog, kCritical);
  ASSERT_FALSE(w.check(*at_2_5(scene, s)).has_value());
  EXPECT_EQ(w.memory().kinetic_peak, kinetic);
  EXPECT_NEAR(w.memory().elastic_peak, 50.0, 1e-9);
  ParticleState rest = initial_state(scene);
  rest.x[1] = 0.3;  // apart, at rest: all of it dissipated
  ASSERT_FALSE(w.check(*at_2_5(scene, rest)).has_value());
  EXPECT_EQ(w.memory().kinetic_peak, kinetic);
  EXPECT_NEAR(w.memory().elastic_peak, 50.0, 1e-9);
}

// elastic_peak and kinetic_peak go through memory()/restore() (the run loop saves them in its checkpoint
// block): a resumed watchdog judges with the scale the uninterrupted one had.
TEST(Watchdog, PeaksSurviveSaveAndRestore) {
  const Scene scene = two_disks();
  // Passed: a state holding 50 J/m of elastic energy, then one at rest with the disks apart (energy min).
  ParticleState pressed = initial_state(scene);
  pressed.x[1] = 0.29;
  ParticleState rest = initial_state(scene);
  rest.x[1] = 0.3;
  Watchdog before(scene.watchdog, kCritical);
  ASSERT_FALSE(before.check(*at_2_5(scene, pressed)).has_value());
  ASSERT_FALSE(before.check(*at_2_5(scene, rest)).has_value());
  const WatchdogMemory m = before.memory();
  ASSERT_NEAR(m.elastic_peak, 50.0, 1e-9);
  // Kicked: a rise of 2 J/m, 4 % of the elastic peak (passes) but 52 % of the floor (3.85 J/m, would trip).
  ParticleState kicked = rest;
  kicked.vx[0] = std::sqrt(2.0 * 2.0 / rest.mass[0]);
  Watchdog resumed(scene.watchdog, kCritical);
  resumed.restore(m);
  EXPECT_EQ(resumed.memory().elastic_peak, m.elastic_peak);
  EXPECT_EQ(resumed.memory().kinetic_peak, m.kinetic_peak);
  EXPECT_FALSE(resumed.check(*at_2_5(scene, kicked)).has_value());
  EXPECT_FALSE(before.check(*at_2_5(scene, kicked)).has_value());
  // Without the elastic peak the same kick trips: the peak is what made the difference.
  WatchdogMemory lost = m;
  lost.elastic_peak = 0.0;
  Watchdog forgetful(scene.watchdog, kCritical);
  forgetful.restore(lost);
  EXPECT_TRUE(forgetful.check(*at_2_5(scene, kicked)).has_value());
  // Likewise the kinetic peak: a memory with only a kinetic peak of 50 J/m passes the kick.
  WatchdogMemory kinetic = lost;
  kinetic.kinetic_peak = 50.0;
  Watchdog k(scene.watchdog, kCritical);
  k.restore(kinetic);
  EXPECT_FALSE(k.check(*at_2_5(scene, kicked)).has_value());
}

}  // namespace
}  // namespace debrisbox
