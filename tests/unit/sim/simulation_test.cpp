// One running simulation (src/sim/simulation.h) on a few disks: the clock counted in steps, a free fall exactly as
// the leapfrog steps it, a head-on collision that keeps the momentum and is measured from the exact geometry,
// removal, the energies of the mobile disks, an overlap past the watched limit as a step event, the contact
// histories that let a second simulation continue bit for bit, and the loads of recording walls only.
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "model/scene_particles.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

const std::string kLaw = R"({"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 100, "eta_s": 50})";

Scene scene(const std::string& list, const std::string& gravity = "[0, -9.81]", const std::string& walls = "[]") {
  return load_scene_text(R"({"gravity": )" + gravity + R"(, "particles": {"list": )" + list + R"(},
    "geometry": {"walls": )" + walls + R"(},
    "contact": {"particle_particle": )" + kLaw + R"(, "particle_wall": )" + kLaw + R"(},
    "time": {"dt": 1e-4, "end": 1}})",
                         "sim.json");
}

std::unique_ptr<Simulation> simulation(const Scene& s, double time_origin = 0.0, std::int64_t steps = 0) {
  return make_simulation(s, initial_state(s), time_origin, steps);
}

TEST(Simulation, TheClockIsTheOriginPlusTheStepsTimesDt) {
  const Scene s = scene(R"([{"position": [0, 1], "radius": 0.1}])");
  const auto sim = simulation(s, 2.5, 40);
  EXPECT_EQ(sim->time_origin(), 2.5);
  EXPECT_EQ(sim->steps(), 40);
  EXPECT_EQ(sim->time(), 2.5 + 40 * 1e-4);
  sim->step();
  EXPECT_EQ(sim->steps(), 41);
  EXPECT_EQ(sim->time(), 2.5 + 41 * 1e-4) << "counted, never summed";
}

TEST(Simulation, AFreeDiskFallsAsTheLeapfrogStepsItAndAFixedOneStays) {
  const Scene s = scene(R"([{"position": [0, 1], "radius": 0.1}, {"position": [3, 1], "radius": 0.1, "fixed": true}])");
  const auto sim = simulation(s);
  const int n = 250;
  for (int k = 0; k < n; ++k) sim->step();
  const double g = 9.81, dt = 1e-4;
  // v(t + dt/2) = v(t - dt/2) - g dt from v(-dt/2) = 0; y(t + dt) = y(t) + dt v(t + dt/2).
  EXPECT_NEAR(sim->state().vy[0], -g * dt * n, 1e-12);
  EXPECT_NEAR(sim->state().y[0], 1.0 - g * dt * dt * n * (n + 1) / 2.0, 1e-12);
  EXPECT_EQ(sim->state().x[0], 0.0);
  EXPECT_EQ(sim->state().y[1], 1.0);
  EXPECT_EQ(sim->state().vy[1], 0.0);
}

TEST(Simulation, AHeadOnCollisionKeepsTheMomentumAndIsMeasuredFromTheGeometry) {
  const Scene s = scene(R"([{"position": [0, 1], "radius": 0.1, "velocity": [1, 0]},
                            {"position": [0.35, 1], "radius": 0.2, "velocity": [-0.5, 0]}])",
                        "[0, 0]");
  const auto sim = simulation(s);
  const ParticleState& p = sim->state();
  const double momentum = p.mass[0] * p.vx[0] + p.mass[1] * p.vx[1];
  EXPECT_EQ(sim->measure_contacts().touching, 0);
  for (int k = 0; k < 400; ++k) sim->step();  // 0.04 s: they meet after 0.033 s, for about 0.025 s
  const double overlap = 0.3 - (p.x[1] - p.x[0]);
  ASSERT_GT(overlap, 0.0);
  const ContactMeasure c = sim->measure_contacts();
  EXPECT_EQ(c.touching, 1);
  EXPECT_NEAR(c.max_overlap_ratio, overlap / 0.1, 1e-12) << "over the smaller radius";
  EXPECT_EQ(c.max_overlap_particle, 0);
  EXPECT_NEAR(c.elastic_energy, 0.5 * 1e6 * overlap * overlap, 1e-9) << "no shear head-on";
  EXPECT_NEAR(p.mass[0] * p.vx[0] + p.mass[1] * p.vx[1], momentum, 1e-12 * p.mass[1]);
  EXPECT_EQ(p.vy[0], 0.0);
  for (int k = 0; k < 1000; ++k) sim->step();
  EXPECT_LT(p.vx[0], 0.0) << "it bounced";
  EXPECT_NEAR(p.mass[0] * p.vx[0] + p.mass[1] * p.vx[1], momentum, 1e-12 * p.mass[1]);
}

TEST(Simulation, TheEnergiesAreOfTheMobileDisksInTheDomain) {
  const Scene s = scene(R"([{"position": [0, 2], "radius": 0.1, "velocity": [3, 4]},
                            {"position": [1, 5], "radius": 0.1, "fixed": true},
                            {"position": [2, 1], "radius": 0.2, "angular_velocity": 10}])");
  const auto sim = simulation(s);
  const double m0 = 2500 * M_PI * 0.01, m2 = 2500 * M_PI * 0.04;
  const EnergyMeasure e = sim->measure_energy();
  EXPECT_NEAR(e.kinetic, 0.5 * m0 * 25 + 0.5 * (0.5 * m2 * 0.04) * 100, 1e-9);
  EXPECT_NEAR(e.potential, 9.81 * (m0 * 2 + m2 * 1), 1e-9) << "the fixed disk's height is no energy of the run";
  EXPECT_EQ(e.elastic, 0.0) << "it comes with measure_contacts";
  const GravityBook b = gravity_book(sim->state());
  EXPECT_NEAR(b.my, m0 * 2 + m2 * 1, 1e-12);
  EXPECT_NEAR(b.mvx, m0 * 3, 1e-12);
}

TEST(Simulation, ADiskOutsideTheBoxIsRemovedStoppedAndCounted) {
  const Scene s = scene(R"([{"position": [0, 1], "radius": 0.1, "velocity": [1, 0]},
                            {"position": [8, 1], "radius": 0.1, "velocity": [2, 0]}])",
                        "[0, 0]");
  const auto sim = simulation(s);
  sim->restore_removed(5);  // removed before this simulation took over
  EXPECT_EQ(sim->remove_outside({-5, -5}, {5, 5}), 1);
  EXPECT_EQ(sim->removed(), 6);
  EXPECT_EQ(sim->alive_count(), 1);
  EXPECT_EQ(sim->state().alive[1], 0);
  EXPECT_EQ(sim->state().vx[1], 0.0);
  EXPECT_EQ(sim->remove_outside({-5, -5}, {5, 5}), 0) << "once";
  sim->step();
  EXPECT_EQ(sim->state().x[1], 8.0) << "a removed disk no longer moves";
}

TEST(Simulation, AnOverlapPastTheWatchedLimitIsAStepEventNamingTheSmallerDisk) {
  const Scene s = scene(R"([{"position": [0, 1], "radius": 0.2, "velocity": [20, 0]},
                            {"position": [0.35, 1], "radius": 0.1}])",
                        "[0, 0]");
  const auto sim = simulation(s);
  sim->watch_overlaps(0.3);
  for (int k = 0; k < 200 && !sim->event(); ++k) sim->step();
  ASSERT_TRUE(sim->event().has_value());
  const StepEvent& e = *sim->event();
  EXPECT_EQ(e.kind, StepEvent::Kind::deep_overlap);
  EXPECT_EQ(e.particle, 1) << "the smaller disk";
  EXPECT_EQ(e.partner, 0);
  EXPECT_FALSE(e.partner_is_wall);
  EXPECT_GT(e.ratio, 0.3);
  EXPECT_NEAR(e.time, sim->time() - 1e-4, 1e-15) << "the time of the state whose forces the step computed";
}

// A disk sliding on a floor into another: wall and pair histories with shear in them.
Scene sliding() {
  return scene(R"([{"position": [0, 0.0995], "radius": 0.1, "velocity": [2, 0]},
                   {"position": [0.5, 0.0995], "radius": 0.1}])",
               "[0, -9.81]", R"([{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 1}])");
}

TEST(Simulation, RestoredHistoriesLetASecondSimulationContinueBitForBit) {
  const Scene s = sliding();
  const auto a = simulation(s);
  for (int k = 0; k < 1500; ++k) a->step();
  ASSERT_FALSE(a->wall_history().empty());
  const auto b = make_simulation(s, a->state(), a->time_origin(), a->steps());
  b->restore_history(a->pair_history(), a->wall_history());
  b->restore_step_velocity(a->step_vx(), a->step_vy(), a->step_omega());
  const auto forgetful = make_simulation(s, a->state(), a->time_origin(), a->steps());
  for (int k = 0; k < 500; ++k) {
    a->step();
    b->step();
    forgetful->step();
  }
  EXPECT_EQ(a->state().x, b->state().x);
  EXPECT_EQ(a->state().vx, b->state().vx);
  EXPECT_EQ(a->state().omega, b->state().omega);
  EXPECT_NE(a->state().omega, forgetful->state().omega) << "the shear springs matter";
}

TEST(Simulation, OnlyRecordingWallsHaveLoads) {
  const std::string disk = R"([{"position": [0, 0.0995], "radius": 0.1}])";
  const std::string floor = R"([{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 10)";
  const auto quiet = simulation(scene(disk, "[0, -9.81]", floor + "}]"));
  const auto probed = simulation(scene(disk, "[0, -9.81]", floor + R"(, "record_forces": true}])"));
  quiet->step();
  probed->step();
  EXPECT_EQ(quiet->segment_force_y().at(0), 0.0);
  EXPECT_NEAR(probed->segment_force_y().at(0), -1e6 * 5e-4, 1.0) << "the spring of the 0.5 mm overlap, pushing down";
  EXPECT_NEAR(probed->segment_moment().at(0), -1e6 * 5e-4 * 5.0, 5.0) << "about the base (-5, 0), 5 m away";
}

}  // namespace
}  // namespace debrisbox
