// The runs of `debrisbox sweep` (app/sweep/sweep_command.h). Each `--set [SCENE:]/json/pointer=v1,v2,...` is a
// parameter with a list of values (each value read as `--set` reads one, app/chain/chain_overrides.h); the grid is
// every combination of them, the first --set varying slowest, and every grid point runs `seeds` times (seed
// offsets 0 .. seeds - 1). Run k of the sweep writes into run-k, numbered with at least three digits
// (run-000), so that the same sweep always gives each run the same folder.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/scene_json.h"

namespace debrisbox {

struct SweepParameter {
  std::string scene;                // "" for the scene asked for, else the name of a scene of its chain
  std::string pointer;              // e.g. "/time/dt"
  std::vector<std::string> values;  // as given, at least one

  std::string label() const;                    // "[SCENE:]/pointer", how sweep.csv and the plots name it
  Override at(std::size_t value_index) const;   // the override of one of its values
};

// `list` split at the commas outside [...], {...} and "...": a JSON value keeps its own commas, so
// "[0,-9.81],[0,-5]" is two values. An empty list gives one empty value.
std::vector<std::string> split_value_list(const std::string& list);

// "[SCENE:]/pointer=v1,v2,..."; SceneError (file "", path "--set") for a malformed pointer or prefix, an empty
// list or an empty value in it.
SweepParameter parse_sweep_parameter(const std::string& text);

// Each of `sets` parsed; SceneError too when two of them set the same value of the same scene.
std::vector<SweepParameter> parse_sweep_parameters(const std::vector<std::string>& sets);

struct SweepRun {
  std::size_t index = 0;            // position in the sweep, from 0
  std::string folder;               // "run-007"
  std::size_t point = 0;            // grid point, from 0
  std::vector<std::size_t> values;  // per parameter, the index of its value
  int seed_offset = 0;              // 0 .. seeds - 1
};

// Every run: grid point after grid point, the seeds of a point one after the other. `zip`: the points are not the
// grid but the k-th values of every list together (point k), the lists of equal length (SceneError otherwise).
std::vector<SweepRun> sweep_runs(const std::vector<SweepParameter>& parameters, int seeds, bool zip = false);

// The overrides of one run, in parameter order (the seed's is the caller's: it depends on the chain).
std::vector<Override> run_overrides(const std::vector<SweepParameter>& parameters, const SweepRun& run);

}  // namespace debrisbox
