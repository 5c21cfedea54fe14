// Departures (src/sim/departures.h): a particle found outside the domain is recorded (which, when, where, how
// fast) and left to the run loop to remove, unless it left faster than the scene's energy can explain,
// v^2 > 2 E / m with E the kinetic + elastic energy at the start plus gravity's work; then it is a watchdog
// trip ("implausible departure") naming the particle. The record survives a checkpoint (save/restore).
#include "sim/departures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "io/binary_stream.h"
#include "model/scene_particles.h"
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
const Domain kDomain{{-10, -10}, {10, 10}};

// Two disks (r 0.3 m) in a 20 m square: #0 at the origin moving at 10 m/s along x, #1 at rest at (-5, 0),
// with the given gravity.
Scene two_disks(const char* gravity = "[0, 0]") {
  return load_scene_text(std::string(R"({
    "gravity": )") + gravity + R"(,
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "velocity": [10, 0]},
                           {"position": [-5, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "domain": {"min": [-10, -10], "max": [10, 10]},
    "time": {"dt": 1e-3, "end": 10}})",
                         "leave.json");
}

// A simulation of `state` at t = 2 + 500 * 1e-3 = 2.5 s.
std::unique_ptr<Simulation> at_2_5(const Scene& scene, const ParticleState& state) {
  return make_simulation(scene, state, 2.0, 500);
}

TEST(Departures, EnergyBoundIsTheKineticEnergyAtTheStartWithoutGravity) {
  const Scene scene = two_disks();
  const ParticleState s = initial_state(scene);
  const Departures d(*at_2_5(scene, s), kDomain);
  EXPECT_DOUBLE_EQ(d.energy_bound(), 0.5 * s.mass[0] * 100.0);
  EXPECT_TRUE(d.list().empty());
}

TEST(Departures, NormalDepartureIsRecordedNotATrip) {
  const Scene scene = two_disks();
  const ParticleState start = initial_state(scene);
  Departures d(*at_2_5(scene, start), kDomain);
  // #0 carried its whole kinetic energy out through the right side: exactly at the bound, which is physics.
  ParticleState out = start;
  out.x[0] = 10.5;
  out.y[0] = 0.25;
  EXPECT_FALSE(d.record(*at_2_5(scene, out)).has_value());
  ASSERT_EQ(d.list().size(), 1u);
  const Departure& dep = d.list()[0];
  EXPECT_EQ(dep.particle, 0);
  EXPECT_DOUBLE_EQ(dep.time, 2.5);
  EXPECT_EQ(dep.x, 10.5);
  EXPECT_EQ(dep.y, 0.25);
  EXPECT_EQ(dep.speed, 10.0);
  // Slower, through the bottom, another particle: recorded after the first.
  ParticleState later = start;
  later.x[0] = 10.5;
  later.y[1] = -10.01;
  later.vy[1] = -3.0;
  EXPECT_FALSE(d.record(*at_2_5(scene, later)).has_value());
  ASSERT_EQ(d.list().size(), 3u);  // #0 again (the run loop removes them; this one was not) and #1
  EXPECT_EQ(d.list()[2].particle, 1);
  EXPECT_EQ(d.list()[2].speed, 3.0);
  // Removed particles are nobody's concern.
  ParticleState gone = out;
  gone.alive[0] = 0;
  Departures d2(*at_2_5(scene, start), kDomain);
  EXPECT_FALSE(d2.record(*at_2_5(scene, gone)).has_value());
  EXPECT_TRUE(d2.list().empty());
}

TEST(Departures, DepartureFasterThanTheSceneEnergyIsATripNamingTheParticle) {
  const Scene scene = two_disks();
  const ParticleState start = initial_state(scene);
  Departures d(*at_2_5(scene, start), kDomain);
  // #1 (same mass as #0) found out on the left at 10.1 m/s: all of the scene's energy gives it 10 m/s at most.
  ParticleState blown = start;
  blown.x[1] = -10.5;
  blown.vx[1] = -10.1;
  const auto trip = d.record(*at_2_5(scene, blown));
  ASSERT_TRUE(trip.has_value());
  EXPECT_EQ(trip->reason, "implausible departure");
  EXPECT_EQ(trip->particle, 1);
  EXPECT_EQ(trip->x, -10.5);
  EXPECT_EQ(trip->y, 0.0);
  EXPECT_DOUBLE_EQ(trip->time, 2.5);
  EXPECT_CONTAINS(trip->message, "watchdog: particle #1 left the domain at (-10.5, 0) m, t = 2.5 s, at 10.1 m/s, "
                                 "faster than all the energy of the scene could make it (10 m/s): a numerical "
                                 "blow-up, not a departure");
  EXPECT_CONTAINS(trip->message, "reduce /time/dt");
  EXPECT_TRUE(d.list().empty()) << "a trip is not a departure";
}

TEST(Departures, ElasticEnergyAtTheStartCountsInTheBound) {
  // Two disks at rest pressed together by 0.02 m: Kn d^2 / 2 = 200 J/m, all of which one disk could get.
  Scene scene = two_disks();
  ParticleState s = initial_state(scene);
  s.vx[0] = 0.0;
  s.x[1] = -0.58;
  const Departures d(*at_2_5(scene, s), kDomain);
  EXPECT_NEAR(d.energy_bound(), 200.0, 1e-9);
  const double v = std::sqrt(2.0 * 200.0 / s.mass[0]);
  for (const double f : {0.99, 1.01}) {
    SCOPED_TRACE(f);
    Departures fresh = d;
    ParticleState out = s;
    out.x[0] = 10.5;
    out.vx[0] = f * v;
    EXPECT_EQ(fresh.record(*at_2_5(scene, out)).has_value(), f > 1.0);
  }
}

TEST(Departures, DiskFallingOutOfTheDomainUnderGravityIsNoTrip) {
  // A lone disk at rest at the origin falls out through the bottom (y = -10). It is seen only at the
  // watchdog's next look, further down: at y = -10.5 with the speed of a 10.5 m fall, more than the 10 m to
  // the domain's lowest corner give. Gravity's work down to where it is found counts: no trip; faster is one.
  Scene scene = two_disks("[0, -9.81]");
  ParticleState s = initial_state(scene);
  s.vx[0] = 0.0;
  s.alive[1] = 0;  // alone
  const Departures d(*at_2_5(scene, s), kDomain);
  EXPECT_NEAR(d.energy_bound(), s.mass[0] * kG * 10.0, 1e-6);
  for (const double f : {1.0, 1.01}) {
    SCOPED_TRACE(f);
    Departures fresh = d;
    ParticleState out = s;
    out.y[0] = -10.5;
    out.vy[0] = -f * std::sqrt(2.0 * kG * 10.5);
    EXPECT_EQ(fresh.record(*at_2_5(scene, out)).has_value(), f > 1.0);
  }
  // Out through a side, no lower than it started: only the energy it had.
  Departures side = d;
  ParticleState sideways = s;
  sideways.x[0] = 10.5;
  sideways.vx[0] = std::sqrt(2.0 * kG * 10.0) * 1.01;
  EXPECT_TRUE(side.record(*at_2_5(scene, sideways)).has_value());
}

TEST(Departures, SaveAndRestoreRoundTrip) {
  const Scene scene = two_disks();
  const ParticleState start = initial_state(scene);
  Departures d(*at_2_5(scene, start), kDomain);
  ParticleState out = start;
  out.x[0] = 10.5;
  out.y[0] = -0.125;
  out.vx[0] = 7.0;
  ASSERT_FALSE(d.record(*at_2_5(scene, out)).has_value());
  BinaryWriter w;
  d.save(w);

  // Restored into one made from a scene at rest (energy 0): the start's bound and the list come back.
  ParticleState rest = start;
  rest.vx[0] = 0.0;
  Departures resumed(*at_2_5(scene, rest), kDomain);
  ASSERT_EQ(resumed.energy_bound(), 0.0);
  BinaryReader r(w.bytes(), "test");
  resumed.restore(r);
  EXPECT_TRUE(r.at_end());
  EXPECT_EQ(resumed.energy_bound(), d.energy_bound());
  ASSERT_EQ(resumed.list().size(), 1u);
  const Departure& a = d.list()[0];
  const Departure& b = resumed.list()[0];
  EXPECT_EQ(b.particle, a.particle);
  EXPECT_EQ(b.time, a.time);
  EXPECT_EQ(b.x, a.x);
  EXPECT_EQ(b.y, a.y);
  EXPECT_EQ(b.speed, a.speed);
  BinaryWriter again;
  resumed.save(again);
  EXPECT_EQ(again.bytes(), w.bytes());
  // The restored bound judges the next departure as the uninterrupted run would: #1 leaving at 9 m/s passes
  // (bound 10 m/s); with the rest state's bound of 0 it would trip.
  ParticleState next = rest;
  next.x[1] = -10.5;
  next.vx[1] = -9.0;
  EXPECT_FALSE(resumed.record(*at_2_5(scene, next)).has_value());
  Departures not_restored(*at_2_5(scene, rest), kDomain);
  EXPECT_TRUE(not_restored.record(*at_2_5(scene, next)).has_value());
}

TEST(Departures, CorruptSavedStateIsRefused) {
  const Scene scene = two_disks();
  Departures d(*at_2_5(scene, initial_state(scene)), kDomain);
  BinaryWriter w;
  w.f64(1.0);
  w.u64(std::numeric_limits<std::uint64_t>::max());  // a count the remaining bytes cannot hold
  BinaryReader r(w.bytes(), "test");
  EXPECT_THROW(d.restore(r), std::runtime_error);
  BinaryWriter cut;
  cut.f64(1.0);
  BinaryReader rc(cut.bytes(), "test");
  EXPECT_THROW(d.restore(rc), std::runtime_error);
}

}  // namespace
}  // namespace debrisbox
