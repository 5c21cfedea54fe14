// Builds a Simulation straight from scene JSON text, as the program does, for the verification tests.
#pragma once

#include <memory>
#include <string>

#include "model/scene_particles.h"
#include "model/wall_segments.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"

namespace debrisbox::testing {

inline std::unique_ptr<Simulation> make_simulation(const std::string& json) {
  const Scene scene = load_scene_text(json, "test.json");
  return debrisbox::make_simulation(scene, initial_state(scene));
}

}  // namespace debrisbox::testing
