// Hard case 3: high-speed impacts on a thin wall and on a bed of fixed disks. A wall is a line with no
// thickness: once a disk's centre is through it, the spring pushes the disk out on the far side. A small disk
// thrown at a thin wall at 200 m/s used to pass through, be "removed" when it left the domain, watchdog ok,
// exit 0 (the overlap check ran every 50 steps and saw nothing: a wall overlap never exceeds the radius).
// Now the force loop tests every wall candidate for a centre that crossed the element in the last step, the
// broad phase makes every element a disk's path swept over a candidate (a disk moving a radius or more per
// step), and overlaps are watched every step (Simulation::event); the watchdog turns the event into a trip.
// Asserted: at every speed the disk either rebounds (no event, back on its side, moving away) or the step
// reports the crossing or the overlap before the disk is through; never a pass-through without an event.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "model/wall_segments.h"
#include "physics/physics_fixture.h"
#include "sim/watchdog.h"

namespace debrisbox {
namespace {

// A disk of r = 0.05 m (2650 kg/m^3: m = 20.8 kg/m) at x = -0.2 m flying at +x onto a thin wall x = 0,
// |y| <= 1 m. Undamped, the wall spring stops it within its radius up to v = r sqrt(Kn / m) = 110 m/s
// (Kn 1e8 N/m): 20, 50 and 100 m/s rebound; 200 m/s would go through.
std::string thin_wall(double speed, double dt) {
  return R"({"particles": {"list": [{"position": [-0.2, 0], "radius": 0.05, "velocity": [)" + std::to_string(speed) +
         R"(, 0]}]},
    "geometry": {"walls": [{"name": "thin", "points": [[0, -1], [0, 1]]}]},
    "contact": {"particle_particle": {"kn": 1e8, "ks": 3e7, "mu": 0.3, "restitution": 0.5},
                "particle_wall": {"kn": 1e8, "ks": 3e7, "mu": 0.3, "restitution": 0.5}},
    "gravity": [0, 0], "time": {"dt": )" + std::to_string(dt) + R"(, "end": 1}})";
}

struct Outcome {
  bool event = false;          // the step reported something
  StepEvent::Kind kind{};
  bool through_unseen = false;  // the centre reached x > 0 with no event
  double x = 0.0, vx = 0.0;     // at the end (or at the event)
};

Outcome throw_at_wall(double speed, double dt, int steps) {
  auto sim = testing::make_simulation(thin_wall(speed, dt));  // overlaps not watched: the crossing test alone
  const ParticleState& s = sim->state();
  Outcome o;
  bool through = false;  // the centre was past the wall after the previous step
  for (int k = 0; k < steps; ++k) {
    sim->step();
    if (sim->event()) {
      o.event = true;
      o.kind = sim->event()->kind;
      break;
    }
    // The crossing is seen by the force loop of the step after it (which tests the move it made): a centre
    // still past the wall one step later with no event went through unseen.
    if (through && s.x[0] > 0.0) o.through_unseen = true;
    through = s.x[0] > 0.0;
  }
  o.x = s.x[0];
  o.vx = s.vx[0];
  return o;
}

TEST(Tunnelling, SlowerImpactsOnAThinWallRebound) {
  for (double v : {20.0, 50.0, 100.0}) {
    const Outcome o = throw_at_wall(v, 1e-6, 20000);  // 20 ms: reaches the wall after 3 ms
    EXPECT_FALSE(o.event) << v << " m/s";
    EXPECT_FALSE(o.through_unseen) << v << " m/s";
    EXPECT_LT(o.x, -0.05) << v << " m/s: back on its side";
    EXPECT_LT(o.vx, 0.0) << v << " m/s: moving away";
    // Restitution 0.5 (the no-tension clip makes the rebound livelier, never faster than the impact).
    EXPECT_GT(-o.vx, 0.4 * v) << v << " m/s";
    EXPECT_LT(-o.vx, v) << v << " m/s";
  }
}

TEST(Tunnelling, AThinWallCrossedAt200MetresPerSecondIsReportedTheStepItHappens) {
  const Outcome o = throw_at_wall(200.0, 1e-6, 20000);
  ASSERT_TRUE(o.event);
  EXPECT_EQ(o.kind, StepEvent::Kind::wall_crossing);
  EXPECT_FALSE(o.through_unseen);
  // Reported by the step after the crossing: the centre is past the line by at most 2 v dt (0.4 mm).
  EXPECT_GT(o.x, 0.0);
  EXPECT_LE(o.x, 2 * 200.0 * 1e-6 * 1.01);
}

TEST(Tunnelling, ADiskJumpingOverTheWallInOneStepIsStillSeen) {
  // 5000 m/s at dt = 1e-4 s: 0.5 m a step, 25 diameters of a r = 0.01 m disk, from 0.15 m before the wall.
  // No position of the disk ever overlaps the wall, and neither its first box (inserted at rest in the
  // tree, no look-ahead) nor the one it moves to past the wall covers the wall: only the swept path does.
  const std::string json = R"({"particles": {"list": [{"position": [-0.15, 0.3], "radius": 0.01,
                                                       "velocity": [5000, 0]}]},
    "geometry": {"walls": [{"name": "thin", "points": [[0, -1], [0, 1]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 3e5, "mu": 0.3, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 3e5, "mu": 0.3, "restitution": 0.5}},
    "gravity": [0, 0], "time": {"dt": 1e-4, "end": 1}})";
  auto sim = testing::make_simulation(json);
  const ParticleState& s = sim->state();
  int steps = 0;
  while (!sim->event() && steps < 20) {
    sim->step();
    ++steps;
  }
  ASSERT_TRUE(sim->event()) << "the disk is at x = " << s.x[0] << " m";
  EXPECT_EQ(sim->event()->kind, StepEvent::Kind::wall_crossing);
  EXPECT_EQ(sim->event()->particle, 0);
  // The wall splits into two 1 m elements; the path at y = 0.3 m crosses the upper one.
  EXPECT_EQ(sim->event()->partner, 1);
  // Through after the first step (0.35 m), reported by the next step's force loop (then at 0.85 m).
  EXPECT_EQ(steps, 2);
  EXPECT_NEAR(s.x[0], 0.85, 1e-9);
}

TEST(Tunnelling, TheWatchdogStopsTheRunNamingTheDiskTheWallAndTheStiffnessNeeded) {
  auto sim = testing::make_simulation(thin_wall(200.0, 1e-6));
  while (!sim->event() && sim->steps() < 20000) sim->step();
  WatchdogSettings settings;
  Watchdog dog(settings, 9e-4);
  const auto trip = dog.check(*sim);
  ASSERT_TRUE(trip);
  EXPECT_EQ(trip->reason, "wall crossed");
  EXPECT_EQ(trip->particle, 0);
  EXPECT_NE(trip->message.find("crossed wall element #0 (/geometry/walls/0)"), std::string::npos) << trip->message;
  // m v^2 / r^2 at the crossing speed (slowed a little by the spring): about 20.8 * 200^2 / 0.05^2 = 3.3e8.
  EXPECT_NE(trip->message.find("/contact/particle_wall/kn to at least"), std::string::npos) << trip->message;
}

// The same impact at 200 m/s on ground: a floor whose lower side is solid (solid_side "right", walking +x).
// Its face pushes back a centre that got behind it, as a thick wall would: the disk rebounds, no event.
TEST(Tunnelling, GroundPushesBackADiskWhoseCentreGotBehindItsFace) {
  const std::string json = R"({"particles": {"list": [{"position": [0.3, 0.2], "radius": 0.05,
                                                       "velocity": [0, -200]}]},
    "geometry": {"walls": [{"name": "ground", "points": [[-1, 0], [1, 0]], "solid_side": "right"}]},
    "contact": {"particle_particle": {"kn": 1e8, "ks": 3e7, "mu": 0.3, "restitution": 0.5},
                "particle_wall": {"kn": 1e8, "ks": 3e7, "mu": 0.3, "restitution": 0.5}},
    "gravity": [0, 0], "time": {"dt": 1e-6, "end": 1}})";
  auto sim = testing::make_simulation(json);
  const ParticleState& s = sim->state();
  double deepest = 0.0, deepest_measured = 0.0;
  for (int k = 0; k < 20000; ++k) {
    sim->step();
    ASSERT_FALSE(sim->event()) << "step " << k;
    deepest = std::max(deepest, 0.05 - s.y[0]);
    deepest_measured = std::max(deepest_measured, sim->measure_contacts().max_overlap_ratio);
  }
  EXPECT_GT(s.y[0], 0.05) << "back above the ground";
  EXPECT_GT(s.vy[0], 0.4 * 200.0) << "rebounding (restitution 0.5, livelier with the no-tension clip)";
  // The centre went behind the face (overlap above the radius) and the spring still acted: undamped it would
  // stop at v sqrt(m / Kn) = 200 * 4.56e-4 = 0.091 m = 1.82 r; the dashpot stops it sooner.
  EXPECT_GT(deepest, 0.05);
  EXPECT_LT(deepest, 0.0912);
  EXPECT_NEAR(deepest_measured, deepest / 0.05, 0.01) << "measure_contacts sees the same overlap";
}

TEST(Tunnelling, DepthBehindAFaceIsZeroOnTheOpenSideAndPastTheEnds) {
  WallSegment s;  // from (0, 0) along +x, 2 m, open on the left (+y)
  s.ux = 1.0;
  s.length = 2.0;
  s.open = 1;
  EXPECT_EQ(depth_behind(s, 1.0, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(depth_behind(s, 1.0, -0.3), 0.3);
  EXPECT_EQ(depth_behind(s, -0.1, -0.3), 0.0) << "past the start";
  EXPECT_EQ(depth_behind(s, 2.1, -0.3), 0.0) << "past the end";
  s.open = -1;
  EXPECT_DOUBLE_EQ(depth_behind(s, 1.0, 0.3), 0.3);
  s.open = 0;
  EXPECT_EQ(depth_behind(s, 1.0, -0.3), 0.0) << "a thin wall has no behind";
}

// A small disk (r = 0.05 m) dropped at speed onto a bed of touching fixed disks (r = 0.3 m, centres on
// y = 0): the gap between two touching bed disks is closed, so below y = 0 it can only be by passing
// through one. Particle-particle Kn 1e8 N/m: undamped the pair spring stops it within its radius up to
// about r sqrt(Kn / m_eff) = 110 m/s (m_eff = m, the bed is fixed).
TEST(Tunnelling, ImpactsOnAFixedDiskBedReboundOrAreReported) {
  for (double v : {20.0, 50.0, 100.0, 200.0}) {
    std::string bed;
    for (int k = -3; k <= 3; ++k) {
      bed += R"({"position": [)" + std::to_string(0.6 * k) + R"(, 0], "radius": 0.3, "fixed": true}, )";
    }
    // Aimed at the top of the middle bed disk, slightly off centre (it would otherwise stay on the axis).
    const std::string json = R"({"particles": {"list": [)" + bed + R"({"position": [0.05, 0.6], "radius": 0.05,
        "velocity": [0, )" + std::to_string(-v) + R"(]}]},
      "contact": {"particle_particle": {"kn": 1e8, "ks": 3e7, "mu": 0.3, "restitution": 0.5}},
      "gravity": [0, -9.81], "time": {"dt": 1e-6, "end": 1}})";
    auto sim = testing::make_simulation(json);
    sim->watch_overlaps(0.8);
    const ParticleState& s = sim->state();
    bool below_unseen = false;
    for (int k = 0; k < 20000 && !sim->event(); ++k) {
      sim->step();
      if (!sim->event() && s.y[7] < 0.0) below_unseen = true;  // the overlap is seen long before
    }
    EXPECT_FALSE(below_unseen) << v << " m/s: passed through the bed unreported";
    if (v <= 50.0) {
      EXPECT_FALSE(sim->event()) << v << " m/s";
      EXPECT_GT(s.vy[7], 0.0) << v << " m/s: rebounds";
    }
    if (v >= 200.0) {
      ASSERT_TRUE(sim->event()) << v << " m/s: faster than the spring can stop within the limit";
      EXPECT_EQ(sim->event()->kind, StepEvent::Kind::deep_overlap);
      EXPECT_EQ(sim->event()->particle, 7) << "the smaller disk is named";
      EXPECT_GT(sim->event()->ratio, 0.8);
    }
  }
}

}  // namespace
}  // namespace debrisbox
