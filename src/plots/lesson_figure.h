// The figure of a demo's lesson (observers/lesson_measure.h): lesson.csv's first column as x, every other as a
// curve, labelled as the measure's "measured.plot" block in summary.json says ({"x": label, "y": label,
// "curves": [one label per curve]}; absent: the column names). Part of plot_run (plots/plot_figures.h).
#pragma once

#include <optional>

#include "plots/figure_inputs.h"
#include "plots/gnuplot.h"

namespace debrisbox {

// Nothing when the run has no lesson.csv (or it has no rows).
std::optional<GnuplotFigure> lesson_figure(const RunFolder& run, int height);

}  // namespace debrisbox
