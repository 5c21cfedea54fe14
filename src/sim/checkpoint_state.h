// The simulation's part of a checkpoint (io/states/checkpoint.h), and a particle state read back from one:
// the bridge between the file format, which knows only plain arrays, and the running simulation.
#pragma once

#include <string>

#include "io/states/checkpoint.h"
#include "model/particle_state.h"
#include "sim/simulation.h"

namespace debrisbox {

// The simulation's state and contact histories, without observer blocks.
Checkpoint make_checkpoint(const Simulation& sim, const std::string& scene_name, const std::string& scene_hash);

// Particle state of a checkpoint, masses computed with `density`.
ParticleState checkpoint_state(const Checkpoint& c, double density);

}  // namespace debrisbox
