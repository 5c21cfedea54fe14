// `debrisbox verify [--quick] [-o DIR] [--seeds N] [--jobs J] [--cache DIR] [-q]`: how far the results can be
// trusted (DESIGN.md §3c). Two parts:
//   - the analytic part: cases with closed forms (app/verify/analytic/; run_analytic_part below is its one call site);
//   - the scene part: for each scene, N generator seeds of the chain's root (different assemblies: each
//     headline quantity's seed mean and spread), N perturbations of the reference assembly by 10^-9 m
//     (/particles/perturbation: chaos alone), then the reference seed at other Δt and softer Kn
//     (app/verify/verify_plan.h), each variant's deviation in units of both spreads beside its CPU time (the run loop thread's: runs share the cores), energy
//     residual and largest overlap, and the advice: the largest Δt and the softest Kn within the criterion
//     (app/verify/verify_stats.h) with the speed-up each buys.
// Full: the paper's scenes dry_avalanche, debris_flow, wall_impact and deposition (their root, the compaction,
// is what the seeds vary), 16 seeds by default. --quick: scenes/verify/small_flow.json (300 disks on the slope,
// 3 s), 4 seeds, Δt x 0.5 and x 2, Kn x 0.3.
//
// Outputs in DIR (default out/verify/), each written atomically and again after every scene: scenes.csv and
// frontier.csv (app/verify/verify_tables.h), verify.json (app/verify/verify_advice.h; `debrisbox check` reads it),
// plots/frontier.png (app/verify/verify_plot.h; no gnuplot costs only the plot), and each run's folder under
// DIR/<scene>/<group>/run-XXX with the group's sweep.csv. A short report goes to stdout.
//
// Exit status: 0 the study completed (a variant the watchdog stopped is a result: not usable); 2 refused before
// any run (a bad option, a scene that would be refused, DIR in use); 1 a run failed otherwise (the tables say
// which); 130 / 143 stopped by SIGINT / SIGTERM (the tables hold what was done).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace debrisbox {

struct VerifyOptions {
  bool quick = false;
  std::string output_dir;     // empty: out/verify
  std::optional<int> seeds;   // generator seeds and perturbations per scene; none: 4 quick, 16 full
  std::optional<int> jobs;    // runs at once; none: one per core
  std::string cache_dir;      // empty: out/.cache, as for a run
  bool quiet = false;         // no progress lines and no report
};

inline constexpr int kQuickSeeds = 4;
inline constexpr int kFullSeeds = 16;
inline constexpr double kPerturbationDisplacement = 1e-9;  // m

// The scene files of a mode: scenes/ under the working directory when it holds them, else the source tree this
// program was built from.
std::vector<std::string> verify_scene_files(bool quick);

// The analytic part's one call site (returns its exit status).
int run_analytic_part(const VerifyOptions& options, const std::filesystem::path& dir);

int verify_command(const VerifyOptions& options);

}  // namespace debrisbox
