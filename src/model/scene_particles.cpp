#include "model/scene_particles.h"

#include "model/particle_generator.h"
#include "model/perturbation.h"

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
    s.material[i] = p.material;
    if (p.fixed) s.vx[i] = s.vy[i] = s.omega[i] = 0.0;
    s.set_mass_properties(i, scene.density);
  }
  if (scene.particles.perturbation) perturb_particles(*scene.particles.perturbation, s);
  return s;
}

}  // namespace debrisbox
