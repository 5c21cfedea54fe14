// The figures of a sweep (app/sweep/sweep_command.h), into <sweep>/plots/ by gnuplot (plots/gnuplot.h): each
// headline number of sweep.csv against each swept parameter (a --set with more than one value), named
// `<headline>_vs_<parameter>.png` (`final.mean_speed_vs_time_dt.png`). One curve per combination of the other
// swept values; each point the mean over the runs of one grid point that finished, with error bars of one
// sample standard deviation (n - 1) and every run's own value as a dot when there are several seeds. A numeric
// parameter is on a numeric axis (logarithmic when its values are positive and span a factor of 20 or more),
// any other on an axis of its values in --set order. With no swept parameter but several seeds, each headline
// is drawn against the seed. A headline with the same value in every finished run (or fewer than two values)
// is left out. The data are in each script (datablocks), so `cd plots && gnuplot NAME.gp` redraws it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/sweep/sweep_grid.h"
#include "app/sweep/sweep_table.h"
#include "plots/gnuplot.h"

namespace debrisbox {

// The scripts of the figures (not drawn): name and body after render_gnuplot's preamble.
std::vector<GnuplotFigure> sweep_figures(const std::string& scene, const std::vector<SweepParameter>& parameters,
                                         const std::vector<SweepResult>& results, int seeds);

// Draws them into `plots_dir` (800 x 500 pixels); the first failure is thrown once all have been tried.
std::vector<PlotResult> plot_sweep(const std::filesystem::path& plots_dir, const std::string& scene,
                                   const std::vector<SweepParameter>& parameters,
                                   const std::vector<SweepResult>& results, int seeds);

}  // namespace debrisbox
