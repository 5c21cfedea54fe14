// Running one scene's study of `debrisbox verify` (app/verify/verify_plan.h) and reading its runs back. Each group
// of runs is one sweep (app/sweep/sweep_command.h) into DIR/<scene>/<group>/: `seeds` (N generator seeds of the
// chain's root, the first being the reference: the scene as its files say), `perturbations` (the reference
// assembly nudged by /particles/perturbation with seeds 1 .. N), `dt` (the Δt variants, one sweep over the
// values) and one folder per Kn variant (`kn_x0.3`, whose contact blocks and Δt change together). The runs
// share the prerequisite cache, so each prerequisite (a compaction per seed, its debris flow to 6.5 s) is run
// once for every scene of the study.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/verify/verify_plan.h"
#include "app/verify/verify_quantities.h"

namespace debrisbox {

struct RunRecord {
  std::string folder;            // the run's folder, relative to the verify folder ("small_flow/seeds/run-000")
  std::optional<int> status;     // its exit status; none: not run
  std::string message;           // why it failed (its first error line)
  RunMeasures measures;          // of a finished run

  bool done() const { return status && *status == 0 && message.empty(); }
};

struct SceneRuns {
  std::vector<RunRecord> seeds;          // seeds.front() is the reference run
  std::vector<RunRecord> perturbations;  // perturbation seeds 1 .. N of the reference assembly
  std::vector<RunRecord> variants;       // as SceneStudyPlan::variants
  int stop_signal = 0;                   // the SIGINT or SIGTERM that stopped the study, or 0
};

struct StudySettings {
  std::filesystem::path dir;     // the verify folder
  std::string cache_dir;         // the prerequisites' cache (empty: out/.cache, as for a run)
  std::optional<int> jobs;       // runs at once (none: one per core)
  int seeds = 2;                 // generator seeds, the reference's included
  int perturbations = 2;         // perturbed copies of the reference assembly
  double displacement = 1e-9;    // m, of each perturbation
  bool quiet = false;            // no progress lines
};

// The --set list of the perturbation group: `{"displacement": d, "seed": k}` for k = 1 .. count.
std::string perturbation_values(double displacement, int count);

// The rows of a sweep.csv (app/sweep/sweep_table.h): each run's folder, exit status and message; std::runtime_error
// when the file cannot be read or has no run, exit_status or message column.
std::vector<RunRecord> read_sweep_rows(const std::filesystem::path& sweep_csv);

// Runs the study's groups one after the other (each sweep runs its runs J at a time) and reads every run.
// Stops at a signal (SceneRuns::stop_signal; the runs not made are records without a status).
SceneRuns run_scene_study(const SceneStudyPlan& plan, const StudySettings& settings);

}  // namespace debrisbox
