// `debrisbox sweep SCENE --set [SCENE:]/json/pointer=v1,v2,... [--seeds N] [--jobs J] [-o DIR]`: runs every
// combination of the --set lists (app/sweep/sweep_grid.h), each `--seeds N` times with the generator seed of the
// chain's root scene at base, base + 1, ... (base: that scene's seed), as separate processes of this program,
// J at a time, each into DIR/run-XXX with the prerequisites' cache shared (a prerequisite being made by one
// run is waited for by the others, then reused). A progress line goes to stderr (app/sweep/sweep_progress.h);
// DIR/sweep.csv (app/sweep/sweep_table.h) is written again, atomically, as each run ends, and at the end the
// plots of each headline number against each swept value go to DIR/plots/ (app/sweep/sweep_plots.h).
// With --resume, a sweep into a DIR whose sweep.csv says the same (program version, scene and its hash, grid, run
// command) keeps the runs that finished there (exit status 0 and their summary.json) and runs the others.
//
// Exit status: 0 when every run finished (exit status 0); 2 when the sweep itself is refused before any run
// starts (no such scene, a malformed --set or an empty list, --set naming no scene of the chain, --jobs or
// --seeds below 1, --seeds above 1 for a root scene without a generator, DIR in use by another sweep or run);
// 1 when one or more runs failed, whatever their own status (sweep.csv has each one's status and message);
// 130 / 143 when the sweep was stopped by SIGINT / SIGTERM (passed on to the runs going, which write their
// checkpoints; the runs not started are rows without an exit status).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace debrisbox {

struct SweepOptions {
  std::string scene_file;
  std::vector<std::string> sets;  // "[SCENE:]/json/pointer=v1,v2,..."
  int seeds = 1;                  // runs per grid point
  std::optional<int> jobs;        // runs at once; none: one per core
  std::string output_dir;         // empty: out/<scene name>-sweep
  std::string cache_dir;          // empty: out/.cache, as for a run
  bool quiet = false;             // no progress line and no closing line
  bool no_plots = false;          // --no-render: sweep.csv only
  bool zip = false;               // the k-th values of the lists together, not their grid (app/sweep/sweep_grid.h)
  bool resume = false;            // keep the runs an earlier sweep of the same grid into DIR finished (below)
};

// Runs the sweep and returns its exit status (above); prints errors to stderr.
int sweep_command(const SweepOptions& options);

}  // namespace debrisbox
