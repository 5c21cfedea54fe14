// The particles a scene defines itself, as the state a simulation starts from.
#pragma once

#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

// The scene's listed disks, then its generated ones (ids in that order), masses set from its density, then
// moved by particles.perturbation when the scene has one (model/perturbation.h).
// Throws SceneError when the generator cannot place its disks.
ParticleState initial_state(const Scene& scene);

}  // namespace debrisbox
