// Hard case 8: particles leaving the domain. A particle whose centre leaves the domain is removed and counted; one
// that leaves faster than all the energy of the scene could make it (v^2 > 2 E / m, E the kinetic + elastic energy
// at the start plus the work gravity can do on every particle down to the domain's lowest point) is a numerical
// blow-up and stops the run (src/sim/departures.*, Departures::record, called by the run loop before the removal).
// What used to go wrong: a disk blown up to ~300 m/s by a stiff drag was "removed", the watchdog ok, exit 0.
// Asserted, at simulation level with the run loop's looks (tests/hard/hard_fixture.h, Looks: every check_every
// steps, departures, then removal, then the watchdog):
//  - a disk thrown out of a small domain at 5.8 m/s (found at 5.0 m/s) is recorded (one departure: its id, time,
//    place and speed, the speed the leapfrog's exactly, sqrt(vx^2 + (vy0 - n g dt)^2) to 1e-12), removed and
//    counted, and no trip;
//  - a disk whose velocity is set to 1000 m/s after the bound was taken (sqrt(2 E / m) = 14.0 m/s for the two disks
//    at rest: a blow-up as a step would make it) is a trip "implausible departure" naming it (#1, not its resting
//    neighbour #0), with both speeds in the message; it is neither recorded nor removed;
//  - a disk falling freely out of the bottom of the domain is a departure, not a trip (it was one: see the test).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hard_fixture.h"

namespace debrisbox {
namespace {

constexpr double kG = 9.81, kDt = 1e-3;

std::string free_scene(const std::string& list, const std::string& domain) {
  return R"({"name": "departures",
    "particles": {"list": )" + list + R"(},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.3}},
    "domain": )" + domain + R"(,
    "time": {"dt": 1e-3, "end": 10, "output_interval": 0.05}})";
}

TEST(HardDepartures, ADiskThrownOutAtAPlausibleSpeedIsRecordedAndRemoved) {
  // From (0, 0) at (5, 3) m/s out of [-1, 1.1] x [-5, 5]: it leaves through x = 1.1 after 0.22 s, still high in the
  // box (y = 0.42 m).
  const Scene scene = load_scene_text(free_scene(R"([{"position": [0, 0], "radius": 0.1, "velocity": [5, 3]}])",
                                                 R"({"min": [-1, -5], "max": [1.1, 5]})"),
                                      "departures.json");
  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  hard::Looks looks(*sim, scene, *scene.domain, 1.0);
  ASSERT_TRUE(looks.look(*sim));
  // The bound: E = m v0^2 / 2 + m g (y0 - y_min), so sqrt(2 E / m) = sqrt(34 + 2 g 5) = 11.5 m/s.
  const double m = sim->state().mass[0];
  EXPECT_NEAR(looks.departures().energy_bound(), m * (0.5 * 34.0 + kG * 5.0), 1e-9 * m * 60.0);
  while (sim->steps() < 1000 && sim->alive_count() == 1) {
    sim->step();
    ASSERT_TRUE(looks.after_step(*sim)) << looks.trip()->message;
  }
  ASSERT_EQ(looks.departures().list().size(), 1u);
  const Departure& d = looks.departures().list()[0];
  const auto n = sim->steps();
  EXPECT_EQ(n, 250) << "found at the first look (every 50 steps) after crossing x = 1.1 at 0.22 s";
  EXPECT_EQ(d.particle, 0);
  EXPECT_DOUBLE_EQ(d.time, static_cast<double>(n) * kDt);
  EXPECT_GT(d.x, 1.1);
  EXPECT_NEAR(d.x, 5.0 * static_cast<double>(n) * kDt, 1e-9);
  const double vy = 3.0 - static_cast<double>(n) * kG * kDt;  // the half-step velocity after n steps
  EXPECT_NEAR(d.speed, std::hypot(5.0, vy), 1e-12);
  EXPECT_EQ(sim->removed(), 1);
  EXPECT_EQ(sim->alive_count(), 0);
  EXPECT_FALSE(looks.trip());
}

TEST(HardDepartures, ADiskBlownUpPastTheEnergyBoundIsATripNamingIt) {
  // Two disks at rest in [-5, 5]^2, 1 m apart; the bound is taken from this state: E = m g 5 for each, so one disk
  // could at most reach sqrt(2 (2 m g 5) / m) = 14.0 m/s.
  const std::string list = R"([{"position": [-0.5, 0], "radius": 0.1}, {"position": [0.5, 0], "radius": 0.1}])";
  const Scene scene = load_scene_text(free_scene(list, R"({"min": [-5, -5], "max": [5, 5]})"), "departures.json");
  auto at_start = debrisbox::make_simulation(scene, initial_state(scene));
  hard::Looks looks(*at_start, scene, *scene.domain, 1.0);
  // After the bound is taken, disk #1 is given 1000 m/s, as a blow-up in a step would (a Simulation's state is
  // read-only: a new one from the changed state, as from a checkpoint).
  ParticleState state = at_start->state();
  state.vx[1] = 1000.0;
  auto sim = debrisbox::make_simulation(scene, state);
  while (sim->steps() < 1000 && looks.after_step(*sim)) sim->step();
  ASSERT_TRUE(looks.trip()) << "the blown-up disk was counted as leaving";
  EXPECT_EQ(sim->steps(), 50) << "at the first look after leaving (4.5 m at 1000 m/s: 5 steps)";
  const WatchdogTrip& t = *looks.trip();
  EXPECT_EQ(t.reason, "implausible departure");
  EXPECT_EQ(t.particle, 1);
  EXPECT_NEAR(t.x, 0.5 + 50 * kDt * 1000.0, 1e-9);
  EXPECT_NE(t.message.find("particle #1 left the domain"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("at 1000 m/s"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("(14.01 m/s)"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("a numerical blow-up, not a departure"), std::string::npos) << t.message;
  EXPECT_TRUE(looks.departures().list().empty()) << "a blow-up is never counted as leaving";
  EXPECT_EQ(sim->removed(), 0);
  EXPECT_EQ(sim->alive_count(), 2);
}

// A bug of the first version of the bound (f9f421c, src/sim/departures.cpp; fixed in 4218662): a disk falling out of
// the bottom of the domain was reported as a blow-up. The bound counted gravity's work only down to the domain's
// lowest point (2 g * 5 m = 98.1 m^2/s^2 here), but the disk is found outside after falling further, up to check_every
// steps past the edge (here it reaches y = -5 after 1010 steps and is found at the look of step 1050, at
// y = -5.41): its speed is 10.30 m/s against a bound of 9.905 m/s, and the run stopped with exit 3, "implausible
// departure", with nothing wrong. The bound now adds, for the particle judged, the work gravity did on it beyond
// the lowest corner (Departures::record, `beyond`). Checked: found at the first look after leaving, recorded,
// removed, no trip.
TEST(HardDepartures, ADiskFallingOutOfTheBottomIsADeparture) {
  const Scene scene = load_scene_text(free_scene(R"([{"position": [0, 0], "radius": 0.1}])",
                                                 R"({"min": [-5, -5], "max": [5, 5]})"),
                                      "departures.json");
  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  hard::Looks looks(*sim, scene, *scene.domain, 1.0);
  ASSERT_TRUE(looks.look(*sim));
  while (sim->steps() < 2000 && sim->alive_count() == 1 && looks.after_step(*sim)) sim->step();
  EXPECT_FALSE(looks.trip()) << looks.trip()->message;
  ASSERT_EQ(looks.departures().list().size(), 1u);
  const Departure& d = looks.departures().list()[0];
  EXPECT_EQ(d.particle, 0);
  EXPECT_DOUBLE_EQ(d.time, 1.05);
  EXPECT_NEAR(d.speed, 1050 * kG * kDt, 1e-9);  // the half-step velocity after 1050 steps of free fall
  EXPECT_LT(d.y, -5.0);
  EXPECT_EQ(sim->removed(), 1);
}

}  // namespace
}  // namespace debrisbox
