// `debrisbox check SCENE.json`: load and validate the scene (and its chain) and print what will be
// simulated, without simulating. Exit 0 when the scene would run, 2 when it would be refused.
#pragma once

#include <string>
#include <vector>

#include "scene/load_scene.h"

namespace debrisbox {

int check_command(const std::string& scene_file, const std::vector<Override>& overrides);

}  // namespace debrisbox
