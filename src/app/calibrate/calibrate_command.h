// `debrisbox calibrate SPEC.json [-o DIR] [--jobs J] [--resume]`: searches the parameters of a spec
// (app/calibrate/calibrate_spec.h) for the values that meet its targets (app/calibrate/calibrate_targets.h).
// Round 0 runs the space-filling start, each later round the points drawn where the earlier ones did best
// (app/calibrate/calibrate_search.h). A round runs, for each scene of the spec, one sweep of its points
// (app/sweep/sweep_command.h, --zip, `seeds` runs per point) into DIR/round-R/<scene>/, with the prerequisites'
// cache shared. After each round DIR/points.csv and DIR/best.json are written again (atomically); at the end the
// best point's scenes, ready to run, go to DIR/best/ and the plots to DIR/plots/ (app/calibrate/calibrate_report.h).
//
// DIR keeps the spec it was started with (DIR/spec.json). A campaign stopped (a signal, a killed process) continues
// with the same command and --resume: the rounds are drawn again from the same seeds and the results already in
// DIR, and only the runs that did not finish are run, so that it ends where the uninterrupted campaign would.
//
// Exit status: 0 when the campaign ran to its end (runs that failed are points that meet no target, and say so in
// points.csv); 2 when refused before any run (a bad spec, a pointer or value no scene of the chains takes, a
// folder holding another campaign without --resume, or with --resume a campaign of another spec), or after the
// first round when a target's quantity is in no finished run's summary.json; 130 / 143 when stopped by SIGINT /
// SIGTERM.
#pragma once

#include <optional>
#include <string>

namespace debrisbox {

struct CalibrateOptions {
  std::string spec_file;
  std::string output_dir;  // empty: out/<spec name>-calibrate
  std::string cache_dir;   // empty: out/.cache, as for a run
  std::optional<int> jobs;
  bool resume = false;
  bool quiet = false;
  bool no_plots = false;
};

int calibrate_command(const CalibrateOptions& options);

}  // namespace debrisbox
