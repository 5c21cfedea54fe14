// Drawing a figure with gnuplot (pngcairo), and the pieces of script text every figure uses.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace debrisbox {

struct PlotResult {
  std::string name;    // figure name, e.g. "mean_velocity"
  std::string png;     // path of the PNG
  std::string script;  // path of the gnuplot script that drew it
};

// A figure to draw: its file name (no extension) and its script after the preamble render_gnuplot writes.
struct GnuplotFigure {
  std::string name;
  std::string body;
};

// The step every figure goes through: writes <plots_dir>/<name>.gp (atomically) as the terminal,
// output and datafile settings followed by `body`, runs gnuplot on it from plots_dir, and puts the
// PNG in place only once gnuplot has succeeded, so a failed plot leaves any earlier PNG untouched
// and no partial one. On failure the .gp is kept for debugging and std::runtime_error carries its
// path and gnuplot's messages. std::invalid_argument for a name that is not a plain file name or a
// size outside 16..20000 pixels.
PlotResult render_gnuplot(const std::string& plots_dir, const std::string& name, const std::string& body,
                          int width, int height);

// render_gnuplot for each figure, as many gnuplot processes at once as there are cores; the results in
// figure order. The first failure, in figure order, is thrown once all have finished.
std::vector<PlotResult> render_gnuplot_all(const std::filesystem::path& plots_dir,
                                           const std::vector<GnuplotFigure>& figures, int width, int height);

// std::invalid_argument unless both sides are within 16..20000 pixels.
void check_plot_size(int width, int height);

namespace gnuplot {

// `s` as a gnuplot single-quoted string: only the quote itself needs escaping, by doubling it.
std::string quote(const std::string& s);

// A constant written into a script: %.10g, enough digits that the plotted constants are the run's
// values, not rounded ones; "NaN" for NaN and the infinities.
std::string number(double v);

// The data file as the script in `plots_dir` must name it: relative, so that a run folder can be
// moved or shared with its plots and the scripts still run.
std::string data_path(const std::filesystem::path& plots_dir, const std::filesystem::path& file);

// A boxed key in the top left corner holding `rows` entries, with the y range stretched upwards by the
// key's height (estimated for an image `height` pixels high) so that it covers no data.
std::string top_left_key(int rows, int height);

}  // namespace gnuplot

}  // namespace debrisbox
