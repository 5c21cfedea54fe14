// `debrisbox SCENE.json`: plan the chain, obtain the starting state (fresh, resumed, or a prerequisite's
// cached checkpoint), run to the end with the observers, and write the outputs and the summary.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/chain/scene_plan.h"
#include "app/exit_status.h"
#include "model/particle_state.h"
#include "scene/load_scene.h"

namespace debrisbox {

struct RunOptions {
  std::string scene_file;
  std::vector<Override> overrides;
  std::string output_dir;        // empty: out/<scene name>
  std::string cache_dir;         // empty: out/.cache
  std::optional<double> until;   // stop at this simulated time instead of /time/end
  std::string resume;            // a checkpoint of this scene, a run folder, or "auto" (app/run/resume.h)
  bool quiet = false;
  bool no_render = false;        // no frames, video or plots
};

// Runs and returns the exit status; prints errors to stderr.
int run_command(const RunOptions& options);

// The state the scene asked for in `plan` starts from, and its clock: the root's own particles, or a chained
// scene's prerequisite state (taken from the cache in `cache_dir`, empty: out/.cache, or run into it, as a run
// of the scene would). nullopt, with `status` the prerequisite's exit status, when a prerequisite failed.
struct SceneStart {
  ParticleState particles;
  double time_origin = 0.0;
};
std::optional<SceneStart> scene_start(const ScenePlan& plan, const std::string& cache_dir, bool quiet, int& status);

}  // namespace debrisbox
