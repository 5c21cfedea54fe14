// PNG plots of the paper's figures from a finished run's analysis CSVs (issue 4, "Plots"), drawn
// by gnuplot's pngcairo terminal.
//
// Each figure is a self-contained gnuplot script kept beside its PNG in <run>/plots/, reading the
// run's CSVs by relative path ('../mean_velocity.csv'), so that a user can restyle a figure and
// redraw it with `cd plots && gnuplot <name>.gp` without debrisbox. Values that gnuplot cannot
// read from the CSVs (fit parameters, the wall design force) are written into the script as named
// variables with a comment saying where they came from.
//
// Figures made by plot_run, each only when its input files exist in the run:
//   mean_velocity        mean flow velocity vs time (Fig. 12); for the deposition also the
//                        head-sample mean velocity (Fig. 24)          <- mean_velocity.csv
//   velocity_profiles    u vs height above the bed per profile time, with the fitted Takahashi
//                        profile u = u_s (1 - (1 - z/h)^1.5) (Figs 5, 6 / 22, 23)
//                                                  <- velocity_profiles.csv, profile_fits.csv
//   wall_force_<wall>    total normal force, interval mean and peak, with the design estimate
//                        (Fig. 17)                 <- wall_<wall>.csv, summary.json
//   wall_moment_<wall>   base moment (Fig. 18)     <- wall_<wall>.csv
//   wall_runup_<wall>    max run-up height along the wall   <- wall_<wall>_runup.csv
//   passes               mean passes per radius class (Fig. 26)    <- passes_by_radius.csv
//   head_radii           radius vs rank from the head, initial and final, with their
//                        least-squares lines (Figs 27-30)   <- head_radii.csv, summary.json
//   head_overturn        the head's forward rotation, and its grains laid down and lifted, vs time
//                        (conclusion 5)            <- head_overturn.csv, summary.json
//   lesson               a demo's lesson figure (plots/lesson_figure.h)   <- lesson.csv, summary.json
// and by plot_comparison (both runs must have the input):
//   comparison_mean_velocity   mean flow velocity of both runs (Fig. 12)
//   comparison_head_radii      initial and both final regression lines (Fig. 31)
//   comparison_scattering      isolated particles vs time (flow_metrics.csv)
//
// plot_run is in plots/run_figures.cpp, plot_comparison in plots/comparison_figures.cpp; what both read
// from a run folder is plots/figure_inputs.h, the drawing itself plots/gnuplot.h.
#pragma once

#include <string>
#include <vector>

#include "plots/gnuplot.h"  // PlotResult

namespace debrisbox {

// Writes <run_dir>/plots/<name>.gp and <name>.png for every figure whose inputs exist in the run
// (none, and no plots folder, when there are none). std::runtime_error when run_dir is not a
// folder, an input file cannot be read or lacks a column the figure needs, or gnuplot fails (the
// message names the script); std::invalid_argument for a size outside 16..20000 pixels.
std::vector<PlotResult> plot_run(const std::string& run_dir, int width = 900, int height = 600);

// Comparisons of two runs (dry vs wet), written into <out_dir>/plots; the scripts read the runs'
// CSVs by paths relative to that folder. Errors as for plot_run.
std::vector<PlotResult> plot_comparison(const std::string& run_a, const std::string& run_b,
                                        const std::string& out_dir, int width = 900, int height = 600);

}  // namespace debrisbox
