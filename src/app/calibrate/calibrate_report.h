// What `debrisbox calibrate` writes (app/calibrate/calibrate_command.h):
// - points.csv: every point, round by round: its parameters (numbers, or a choice's option), per target the seed
//   mean, spread, miss (in the target's scale) and whether it is met, then targets met, loss and failed runs;
// - best.json: the best point (most targets met, then least loss), its --set overrides, per target its mean ±
//   spread against what was asked, and the campaign's size;
// - best/: the scenes of the spec's chains with the best point's values written in, ready to run
//   (`debrisbox DIR/best/deposition.json`); each chain's `start.from` names the copy beside it;
// - plots/: each target's mean against each parameter, and each pair of parameters with the points coloured by
//   how many targets they meet.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/calibrate/calibrate_campaign.h"
#include "app/calibrate/calibrate_spec.h"

namespace debrisbox {

struct CampaignSummary {
  std::size_t runs = 0, failed_runs = 0;
  double wall_s = 0.0;
  bool complete = false;  // every round ran
};

std::string points_csv(const CalibrationSpec& spec, const std::vector<CampaignPoint>& points);

// The best point of `points` as best.json's text (null best without points).
std::string best_json(const CalibrationSpec& spec, const std::vector<ScenePointers>& scenes,
                      const std::vector<CampaignPoint>& points, const CampaignSummary& summary);

// Writes DIR/best/: every scene of the chains with `best`'s overrides applied; returns the files written.
std::vector<std::filesystem::path> write_best_scenes(const std::filesystem::path& dir, const CalibrationSpec& spec,
                                                     const std::vector<ScenePointers>& scenes, const CampaignPoint& best);

// Draws the campaign's plots into DIR/plots/; returns how many (a failure is a warning on stderr).
std::size_t plot_campaign(const std::filesystem::path& dir, const CalibrationSpec& spec,
                          const std::vector<CampaignPoint>& points);

}  // namespace debrisbox
