// The domain of a run (particles whose centre leaves it are removed): /domain when the scene gives it, else the
// box of the walls and the root scene's initial particles, widened on every side by half its larger side (at
// least 10 m), so that a particle leaving it has clearly left the scene. What a run uses, what `check`
// estimates with, and the box of an exported LAMMPS deck.
#pragma once

#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

Domain scene_domain(const Scene& scene, const ParticleState& root);

}  // namespace debrisbox
