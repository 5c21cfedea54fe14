// The simulation's part of a checkpoint (src/sim/checkpoint_state.h): everything a simulation is, captured, and
// a particle state rebuilt from it with the masses of the scene's density, from which a simulation with the
// captured histories continues bit for bit.
#include "sim/checkpoint_state.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "version.h"

namespace debrisbox {
namespace {

Scene sliding() {
  return load_scene_text(R"({"particles": {"list": [{"position": [0, 0.0995], "radius": 0.1, "velocity": [2, 0]},
                                                    {"position": [0.5, 0.0995], "radius": 0.1},
                                                    {"position": [-1, 0.1], "radius": 0.1, "fixed": true},
                                                    {"position": [3, 3], "radius": 0.2}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "material": {"density": 2000},
    "time": {"dt": 1e-4, "end": 1}})",
                         "slide.json");
}

TEST(CheckpointState, TheCheckpointHoldsTheSimulationAsItIs) {
  const Scene s = sliding();
  const auto sim = make_simulation(s, initial_state(s), 1.5, 10);
  for (int k = 0; k < 300; ++k) sim->step();
  sim->remove_outside({-4, -4}, {2, 2});
  const Checkpoint c = make_checkpoint(*sim, "slide", "0123456789abcdef");
  EXPECT_EQ(c.program_version, kVersion);
  EXPECT_EQ(c.scene_name, "slide");
  EXPECT_EQ(c.scene_hash, "0123456789abcdef");
  EXPECT_EQ(c.dt, 1e-4);
  EXPECT_EQ(c.time_origin, 1.5);
  EXPECT_EQ(c.steps, 310);
  EXPECT_EQ(c.time(), sim->time());
  EXPECT_EQ(c.removed, 1);
  EXPECT_EQ(c.segment_count, 10u);
  EXPECT_EQ(c.x, sim->state().x);
  EXPECT_EQ(c.omega, sim->state().omega);
  EXPECT_EQ(c.alive, (std::vector<std::uint8_t>{1, 1, 1, 0}));
  EXPECT_EQ(c.fixed, (std::vector<std::uint8_t>{0, 0, 1, 0}));
  EXPECT_EQ(c.walls.size(), sim->wall_history().size());
  EXPECT_FALSE(c.walls.empty());
  EXPECT_TRUE(c.observers.empty()) << "the observers add their own";
}

TEST(CheckpointState, TheStateComesBackWithTheDensitysMassesAndContinuesBitForBit) {
  const Scene s = sliding();
  const auto a = make_simulation(s, initial_state(s));
  for (int k = 0; k < 1500; ++k) a->step();
  const Checkpoint c = make_checkpoint(*a, "slide", "h");
  const ParticleState back = checkpoint_state(c, 2000);
  EXPECT_EQ(back.mass, a->state().mass);
  EXPECT_EQ(back.inv_inertia, a->state().inv_inertia);
  EXPECT_EQ(back.inv_mass[2], 0.0) << "the fixed disk";
  EXPECT_DOUBLE_EQ(checkpoint_state(c, 1000).mass[0], 0.5 * back.mass[0]) << "masses follow the density given";
  const auto b = make_simulation(s, back, c.time_origin, c.steps);
  b->restore_history(c.pairs, c.walls);
  b->restore_step_velocity(c.vx_step, c.vy_step, c.omega_step);
  b->restore_removed(c.removed);
  for (int k = 0; k < 500; ++k) {
    a->step();
    b->step();
  }
  EXPECT_EQ(a->state().x, b->state().x);
  EXPECT_EQ(a->state().y, b->state().y);
  EXPECT_EQ(a->state().omega, b->state().omega);
  EXPECT_EQ(a->time(), b->time());
}

}  // namespace
}  // namespace debrisbox
