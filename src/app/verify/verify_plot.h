// The frontier figure of `debrisbox verify` (app/verify/verify_command.h): per scene, each variant's CPU time against
// its largest error in seed spreads, the variants within the criterion filled, the others open, the
// perturbations' median (what chaos alone does) as a cross, a dashed line at a third of the seed spread. Drawn
// by gnuplot (plots/gnuplot.h) into DIR/plots/frontier.png; its data are in the script (datablocks), so
// `cd plots && gnuplot frontier.gp` redraws it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/verify/verify_study.h"
#include "plots/gnuplot.h"

namespace debrisbox {

// The figure's script after render_gnuplot's preamble.
std::string frontier_figure(const std::vector<SceneStudy>& studies);

// Draws it (900 x 560 pixels); std::runtime_error as render_gnuplot throws (no gnuplot, a failed script).
PlotResult plot_frontier(const std::filesystem::path& plots_dir, const std::vector<SceneStudy>& studies);

}  // namespace debrisbox
