// JSON scene file -> validated Scene.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_json.h"

namespace debrisbox {

// Reads, applies the overrides in order, validates every field and fills defaults.
// Throws SceneError on any problem; never returns a partly valid scene.
Scene load_scene(const std::string& file, const std::vector<Override>& overrides = {});

// Same, from JSON text (the `file` name is used in messages and to resolve start.from).
Scene load_scene_text(const std::string& json_text, const std::string& file,
                      const std::vector<Override>& overrides = {});

// The frame settings of an `output` object holding `frames` (e.g. a run's summary.json settings),
// validated as in a scene; `file` names the source in errors (SceneError).
FrameSettings frame_settings_from_json(const nlohmann::json& output, const std::string& file);

}  // namespace debrisbox
