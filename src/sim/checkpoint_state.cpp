#include "sim/checkpoint_state.h"

#include "version.h"

namespace debrisbox {

Checkpoint make_checkpoint(const Simulation& sim, const std::string& scene_name, const std::string& scene_hash) {
  Checkpoint c;
  c.program_version = kVersion;
  c.scene_name = scene_name;
  c.scene_hash = scene_hash;
  c.dt = sim.terms().dt;
  c.time_origin = sim.time_origin();
  c.steps = sim.steps();
  c.removed = sim.removed();
  c.segment_count = sim.segments().size();
  const ParticleState& s = sim.state();
  c.x = s.x;
  c.y = s.y;
  c.vx = s.vx;
  c.vy = s.vy;
  c.angle = s.angle;
  c.omega = s.omega;
  c.radius = s.radius;
  c.fixed = s.fixed;
  c.alive = s.alive;
  if (sim.semi_implicit()) {
    c.vx_step = sim.step_vx();
    c.vy_step = sim.step_vy();
    c.omega_step = sim.step_omega();
  }
  c.pairs = sim.pair_history();
  c.walls = sim.wall_history();
  return c;
}

ParticleState checkpoint_state(const Checkpoint& c, double density) {
  ParticleState s;
  s.resize(c.x.size());
  s.x = c.x;
  s.y = c.y;
  s.vx = c.vx;
  s.vy = c.vy;
  s.angle = c.angle;
  s.omega = c.omega;
  s.radius = c.radius;
  s.fixed = c.fixed;
  s.alive = c.alive;
  for (std::size_t i = 0; i < s.size(); ++i) s.set_mass_properties(i, density);
  return s;
}

}  // namespace debrisbox
