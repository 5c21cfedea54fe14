#include "app/scene_plan.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "io/content_hash.h"
#include "model/particle_generator.h"
#include "scene/scene_error.h"
#include "version.h"

namespace debrisbox {

ParticleState initial_state(const Scene& scene) {
  std::vector<ParticleSpec> specs = scene.particles.list;
  if (scene.particles.generator) {
    std::vector<ParticleSpec> gen =
        generate_particles(*scene.particles.generator, scene.particles.list, scene.walls, scene.file);
    specs.insert(specs.end(), gen.begin(), gen.end());
  }
  ParticleState s;
  s.resize(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const ParticleSpec& p = specs[i];
    s.x[i] = p.position.x;
    s.y[i] = p.position.y;
    s.vx[i] = p.velocity.x;
    s.vy[i] = p.velocity.y;
    s.omega[i] = p.angular_velocity;
    s.radius[i] = p.radius;
    s.fixed[i] = p.fixed ? 1 : 0;
    if (p.fixed) s.vx[i] = s.vy[i] = s.omega[i] = 0.0;
    s.set_mass_properties(i, scene.density);
  }
  return s;
}

namespace {

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

void check_step(const Scene& scene, const StepLimit& limit) {
  if (scene.time.allow_unstable_dt || !std::isfinite(limit.critical)) return;
  if (scene.time.dt > limit.allowed()) {
    throw SceneError(scene.file, "/time/dt",
                     "a step <= " + num(limit.safe_fraction) + " x the critical step = " + num(limit.allowed()) +
                         " s (critical 2*sqrt(m_min/K_max) = " + num(limit.critical) + " s for m_min = " +
                         num(limit.m_min) + " kg, K_max = " + num(limit.k_max) + " N/m, damping ratio " +
                         num(limit.zeta_max) + ")",
                     num(scene.time.dt) + " s, " + num(scene.time.dt / limit.critical) + " x critical");
  }
}

}  // namespace

ScenePlan plan_scene(const std::string& file, const std::vector<Override>& overrides) {
  ScenePlan plan;
  std::vector<Scene> reversed;
  reversed.push_back(load_scene(file, overrides));
  while (reversed.back().start) {
    const StartFrom& start = *reversed.back().start;
    for (const Scene& seen : reversed) {
      if (std::filesystem::weakly_canonical(seen.file) == std::filesystem::weakly_canonical(start.path)) {
        throw SceneError(reversed.back().file, "/start/from", "a chain of scenes without a cycle",
                         "\"" + start.from + "\", which is already in the chain");
      }
    }
    Scene prereq = load_scene(start.path);
    if (!start.at_end && start.at > prereq.time.end) {
      throw SceneError(reversed.back().file, "/start/at",
                       "a time within " + start.from + "'s run (<= its /time/end = " + num(prereq.time.end) + " s)",
                       num(start.at) + " s");
    }
    reversed.push_back(std::move(prereq));
  }
  plan.chain.assign(reversed.rbegin(), reversed.rend());
  std::string previous;
  for (std::size_t k = 0; k < plan.chain.size(); ++k) {
    const Scene& s = plan.chain[k];
    std::string key = std::string(kVersion) + "\n" + s.identity_json + "\n" + previous;
    previous = hex16(fnv1a64(key));
    plan.hashes.push_back(previous);
  }
  plan.root_state = initial_state(plan.chain.front());
  // Radii never change along the chain; masses follow each scene's own density.
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < plan.root_state.size(); ++i) {
    if (plan.root_state.mobile(i)) r_min = std::min(r_min, plan.root_state.radius[i]);
  }
  for (const Scene& s : plan.chain) {
    const double m_min = s.density * M_PI * r_min * r_min;
    plan.limits.push_back(step_limit(ModelTerms::from_scene(s), m_min));
    check_step(s, plan.limits.back());
  }
  return plan;
}

}  // namespace debrisbox
