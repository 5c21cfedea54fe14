// Builds a Simulation straight from scene JSON text, as the program does, for the verification tests.
#pragma once

#include <memory>
#include <string>

#include "app/scene_plan.h"
#include "model/wall_segments.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"

namespace debrisbox::testing {

inline std::unique_ptr<Simulation> make_simulation(const std::string& json) {
  const Scene scene = load_scene_text(json, "test.json");
  const std::vector<WallSegment> segments = build_wall_segments(scene.walls);
  std::vector<std::uint8_t> record(segments.size(), 0);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    record[k] = scene.walls[static_cast<std::size_t>(segments[k].wall)].record_forces ? 1 : 0;
  }
  return std::make_unique<Simulation>(ModelTerms::from_scene(scene), segments, record, initial_state(scene), 0.0, 0);
}

}  // namespace debrisbox::testing
