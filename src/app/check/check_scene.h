// `debrisbox check SCENE.json [--verify DIR]`: load and validate the scene (and its chain) and print what will be
// simulated, without simulating. Exit 0 when the scene would run, 2 when it would be refused. When a verify
// result (DIR/verify.json of `debrisbox verify`; default out/verify/) has the scene's family, its advice (the
// largest Δt and the softest Kn within the criterion, app/verify/verify_advice.h) is printed too.
#pragma once

#include <string>
#include <vector>

#include "scene/load_scene.h"

namespace debrisbox {

// `verify_dir` empty: out/verify, and nothing is said when it holds no verify.json.
int check_command(const std::string& scene_file, const std::vector<Override>& overrides,
                  const std::string& verify_dir = {});

}  // namespace debrisbox
