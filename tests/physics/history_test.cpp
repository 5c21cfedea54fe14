// Verification 8: tangential history survives a checkpoint. A disk wedged between a 30 degree slope and
// a parallel lid cannot roll (its two contact points would move in opposite directions), so only the
// stretched tangential springs hold it against gravity. Restarting from a checkpoint must keep it put;
// the same restart with the springs' history dropped lets it slip, which shows the test can fail.
// The same wedge on walls of short elements: a contact whose point crosses a joint keeps its history (the
// next element's slot takes the spring over), so the disk ends where it ends on one long element.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

#include "io/states/checkpoint.h"
#include "physics_fixture.h"
#include "sim/checkpoint_state.h"

namespace debrisbox {
namespace {

const double kTheta = 30.0 * M_PI / 180.0;

// The wedge's walls run from the slope's top (the origin) downslope along u; the disk's centre, and so both
// contact points (the feet of the perpendiculars from it), sit `along` metres down from the top.
struct Wedge {
  double element_length = 100;  // m: 100 makes each wall one element
  bool reversed = false;        // each polyline given from its bottom end instead
  double along = 5;             // m
};

std::string wedge_json(const Wedge& w = {}) {
  const double ux = std::cos(kTheta), uy = -std::sin(kTheta);
  const double nx = -uy, ny = ux;
  const double r = 0.3, squeeze = 0.005;  // each wall overlaps the disk by 5 mm
  const double gap = 2 * r - 2 * squeeze;
  const double px = w.along * ux + 0.5 * gap * nx, py = w.along * uy + 0.5 * gap * ny;
  double slope[4] = {0, 0, 10 * ux, 10 * uy};
  double lid[4] = {gap * nx, gap * ny, 10 * ux + gap * nx, 10 * uy + gap * ny};
  if (w.reversed) {
    std::swap(slope[0], slope[2]), std::swap(slope[1], slope[3]);
    std::swap(lid[0], lid[2]), std::swap(lid[1], lid[3]);
  }
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "particles": {"list": [{"position": [%.17g, %.17g], "radius": 0.3}]},
    "geometry": {"walls": [
      {"name": "slope", "points": [[%.17g, %.17g], [%.17g, %.17g]], "element_length": %.17g},
      {"name": "lid", "points": [[%.17g, %.17g], [%.17g, %.17g]], "element_length": %.17g}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.3}},
    "time": {"dt": 2.5e-4, "end": 10, "output_interval": 0.1}})",
                px, py, slope[0], slope[1], slope[2], slope[3], w.element_length, lid[0], lid[1], lid[2], lid[3],
                w.element_length);
  return json;
}

std::unique_ptr<Simulation> resume(const Checkpoint& c) {
  const Scene scene = load_scene_text(wedge_json(), "test.json");
  auto sim = make_simulation(scene, checkpoint_state(c, scene.density), c.time_origin, c.steps);
  sim->restore_history(c.pairs, c.walls);
  sim->restore_step_velocity(c.vx_step, c.vy_step, c.omega_step);
  return sim;
}

TEST(History, StaticFrictionHoldsAcrossACheckpoint) {
  auto one_go = testing::make_simulation(wedge_json());
  while (one_go->time() < 1.0 - 1e-9) one_go->step();
  const Checkpoint saved = decode_checkpoint(encode_checkpoint(make_checkpoint(*one_go, "wedge", "h")), "mem");
  ASSERT_EQ(saved.walls.size(), 2u);  // both wall contacts carry a stretched spring
  const double x1 = one_go->state().x[0], y1 = one_go->state().y[0];
  while (one_go->time() < 2.0 - 1e-9) one_go->step();

  auto resumed = resume(saved);
  while (resumed->time() < 2.0 - 1e-9) resumed->step();
  EXPECT_EQ(resumed->state().x[0], one_go->state().x[0]);  // bit for bit
  EXPECT_EQ(resumed->state().y[0], one_go->state().y[0]);
  EXPECT_LT(std::hypot(resumed->state().x[0] - x1, resumed->state().y[0] - y1), 1e-6);

  Checkpoint forgetful = saved;
  forgetful.walls.clear();
  auto slipped = resume(forgetful);
  while (slipped->time() < 2.0 - 1e-9) slipped->step();
  // Without history the springs must stretch again: the disk drops by about m g sin(theta) / (2 Ks).
  EXPECT_GT(std::hypot(slipped->state().x[0] - x1, slipped->state().y[0] - y1), 1e-4);
}

// Across element joints. With `element_length` 0.1 m the 10 m slope and lid are 100 elements each, and
// their joints sit every 0.1 m along u at the same distances down from the top, so both contact points
// cross the joint 5 m down together. Before the springs hold, the disk creeps down by
//   m g sin(theta) / (2 Ks) = (2500 kg/m^3 pi 0.3^2 m^2) 9.81 m/s^2 0.5 / (2 * 3e6 N/m) = 0.578 mm,
// so a disk whose contact points start 0.3 mm above that joint crosses it with springs holding half the
// load. If the element past the joint started a spring of its own, the disk would creep again and end
// 0.3 mm further down.
const double kCreep = 2500 * M_PI * 0.3 * 0.3 * 9.81 * std::sin(kTheta) / (2 * 3e6);
const double kJoint = 5.0;  // m down from the top
const double kAbove = 0.3e-3;

// Distance of the disk's centre (and contact points) down the slope from its top.
double along(const Simulation& sim) {
  return sim.state().x[0] * std::cos(kTheta) - sim.state().y[0] * std::sin(kTheta);
}

std::unique_ptr<Simulation> run_to(std::unique_ptr<Simulation> sim, double end) {
  while (sim->time() < end - 1e-9) sim->step();
  return sim;
}

// The elements the stretched springs sit on: index k of 100 covers [0.1 k, 0.1 (k + 1)] m down the slope
// when the polyline is given from the top, [10 - 0.1 (k + 1), 10 - 0.1 k] m when given from the bottom;
// the lid's elements follow the slope's (100 + k).
std::vector<std::int32_t> history_segments(const Simulation& sim) {
  std::vector<std::int32_t> out;
  for (const WallHistory& h : sim.wall_history()) out.push_back(h.seg);
  return out;
}
std::vector<std::int32_t> elements_below_joint(bool reversed) {
  return reversed ? std::vector<std::int32_t>{49, 149} : std::vector<std::int32_t>{50, 150};
}
std::vector<std::int32_t> elements_above_joint(bool reversed) {
  return reversed ? std::vector<std::int32_t>{50, 150} : std::vector<std::int32_t>{49, 149};
}

// Both runs start 0.3 mm above the joint; the one on a single 100 m element has no joint to cross. At
// rest both stay within rounding of each other: the element ends are interpolated and the closest point
// is projected from a different start, which moves the overlaps by ~1e-15 m, and in this damped
// equilibrium nothing amplifies that. 1e-9 m leaves six orders of magnitude over that rounding and
// lies five below the 0.3 mm a restarted spring costs.
void expect_joint_keeps_the_spring(bool reversed) {
  Wedge w;
  w.reversed = reversed;
  w.along = kJoint - kAbove;
  auto whole = run_to(testing::make_simulation(wedge_json(w)), 2.0);
  w.element_length = 0.1;
  auto jointed = run_to(testing::make_simulation(wedge_json(w)), 2.0);

  // The reference creeps by the analytic amount (measured 3e-7 off in relative terms; 0.1 % allowed).
  EXPECT_NEAR(along(*whole) - w.along, kCreep, 1e-3 * kCreep);
  // The jointed run did cross: its centre is past the joint and the springs sit on the elements below it.
  EXPECT_GT(along(*jointed), kJoint + 0.25 * kCreep);
  EXPECT_EQ(history_segments(*jointed), elements_below_joint(reversed));
  // ... and ended where the single element's run ended.
  EXPECT_LT(std::hypot(jointed->state().x[0] - whole->state().x[0], jointed->state().y[0] - whole->state().y[0]),
            1e-9);
}

// Points from the top: the contact passes from element 49 to 50, the lower index processed first.
TEST(History, StaticFrictionHoldsAcrossAnElementJoint) { expect_joint_keeps_the_spring(false); }

// Points from the bottom: the contact passes from element 50 to 49, the higher index processed first.
TEST(History, StaticFrictionHoldsAcrossAnElementJointAgainstPointOrder) { expect_joint_keeps_the_spring(true); }

// A restart with the springs still on the elements above the joint, from what a checkpoint keeps (the
// state and the (particle, element, shear) triples of wall_history()): the restarted run must make the
// same handover and reproduce the uninterrupted run bit for bit.
TEST(History, ARestartBeforeTheJointMakesTheSameHandover) {
  Wedge w;
  w.element_length = 0.1;
  w.along = kJoint - kAbove;
  auto one_go = testing::make_simulation(wedge_json(w));
  while (along(*one_go) < kJoint - 0.1 * kAbove && one_go->time() < 1.0) one_go->step();  // 0.03 mm above it
  ASSERT_EQ(history_segments(*one_go), elements_above_joint(false));

  const Scene scene = load_scene_text(wedge_json(w), "test.json");
  auto restarted = make_simulation(scene, one_go->state(), one_go->time_origin(), one_go->steps());
  restarted->restore_history(one_go->pair_history(), one_go->wall_history());
  restarted->restore_step_velocity(one_go->step_vx(), one_go->step_vy(), one_go->step_omega());
  one_go = run_to(std::move(one_go), 2.0);
  restarted = run_to(std::move(restarted), 2.0);

  EXPECT_EQ(history_segments(*restarted), elements_below_joint(false));
  EXPECT_EQ(restarted->state().x[0], one_go->state().x[0]);  // bit for bit
  EXPECT_EQ(restarted->state().y[0], one_go->state().y[0]);
  EXPECT_NEAR(along(*restarted) - w.along, kCreep, 1e-3 * kCreep);
}

}  // namespace
}  // namespace debrisbox
