// The campaign of `debrisbox calibrate` (app/calibrate/calibrate_command.h): its points, what each scene of the spec
// is given at a point, and running a round through sweeps.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/calibrate/calibrate_search.h"
#include "app/calibrate/calibrate_spec.h"
#include "app/calibrate/calibrate_targets.h"

namespace debrisbox {

// One scene of the spec and the parameters' pointers its chain takes: (parameter index, "[SCENE:]/pointer").
struct ScenePointers {
  std::string file, name;
  std::vector<std::pair<std::size_t, std::string>> pointers;
  std::vector<std::pair<std::string, std::string>> fixed;  // the spec's fixed values its chain takes
};

// Every scene of the spec with the pointers its chain takes. SceneError (exit 2) when a scene's chain does not
// load, a pointer's SCENE names no scene of any chain, two parameters set one value of one scene, or a chain
// refuses the parameters at either end of their ranges (each choice at its first and last option).
std::vector<ScenePointers> plan_scenes(const CalibrationSpec& spec);

struct CampaignPoint {
  int round = 0;
  std::size_t index = 0;  // within its round
  UnitPoint u;
  std::vector<TargetResult> results;  // per target
  double loss = 0.0;                  // NaN when a target has no value
  std::size_t met = 0;
  std::size_t failed_runs = 0;
};

// The --set lists of one scene's sweep over `points` (zipped: the k-th value of each list is point k).
std::vector<std::string> sweep_sets(const CalibrationSpec& spec, const ScenePointers& scene,
                                    const std::vector<UnitPoint>& points);

// The overrides of the best point as --set texts, for the scene of `scene` (prefixes kept).
std::vector<std::string> point_sets(const CalibrationSpec& spec, const ScenePointers& scene, const UnitPoint& u);

struct RoundSettings {
  std::filesystem::path dir;  // the campaign's folder
  std::string cache_dir;
  std::optional<int> jobs;
  bool quiet = false;
};

// Runs round `round` of `points` (a sweep per scene into DIR/round-R/<scene>, continuing what an earlier try left)
// and judges each point. Returns the points; `stop_signal` is the signal that stopped a sweep, or 0, and
// `refused` true when a sweep was refused (exit 2; its error printed).
std::vector<CampaignPoint> run_round(const CalibrationSpec& spec, const std::vector<ScenePointers>& scenes, int round,
                                     const std::vector<UnitPoint>& points, const RoundSettings& settings,
                                     int& stop_signal, bool& refused);

// After the first round: SceneError (exit 2) naming a target whose quantity no finished run of its scene had in
// its summary.json (a misspelt path, an analysis its scene does not run), with what the summary has where the
// path leaves it. Nothing when each target was found in some run, or no run of its scene finished.
void check_targets_found(const CalibrationSpec& spec, const std::filesystem::path& round_dir);

// The best point: most targets met, then least loss (a point without a loss last); null for none.
const CampaignPoint* best_point(const std::vector<CampaignPoint>& points);

}  // namespace debrisbox
