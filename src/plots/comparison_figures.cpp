// The figures comparing two runs (plot_comparison in plots/plot_figures.h).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plots/figure_inputs.h"
#include "plots/gnuplot.h"
#include "plots/plot_figures.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

using gnuplot::number;
using gnuplot::quote;
using gnuplot::top_left_key;

// The two runs as the figures name them, and where the scripts are written.
struct RunPair {
  RunFolder a, b;
  std::string name_a, name_b, versus;
  fs::path plots_dir;

  // "data_a = '...'\ndata_b = '...'\n": `file` of each run, by its path relative to the plots folder.
  std::string paths(const char* file) const {
    return "data_a = " + quote(gnuplot::data_path(plots_dir, a.dir / file)) +
           "\ndata_b = " + quote(gnuplot::data_path(plots_dir, b.dir / file)) + "\n";
  }
};

RunPair load_pair(const std::string& run_a, const std::string& run_b, const std::string& out_dir) {
  RunPair p;
  p.a = load_run_folder(run_a);
  p.b = load_run_folder(run_b);
  p.plots_dir = fs::path(out_dir) / "plots";
  // Both scenes may share a name (the same scene run twice); the folder then tells them apart.
  p.name_a = p.a.scene;
  p.name_b = p.b.scene;
  if (p.name_a == p.name_b) {
    p.name_a += " (" + p.a.dir.filename().string() + ")";
    p.name_b += " (" + p.b.dir.filename().string() + ")";
  }
  p.versus = p.name_a + " vs " + p.name_b;
  return p;
}

std::optional<GnuplotFigure> mean_velocity_comparison(const RunPair& p, int height) {
  const std::optional<CsvTable> ma = read_if_present(p.a.dir / "mean_velocity.csv");
  const std::optional<CsvTable> mb = read_if_present(p.b.dir / "mean_velocity.csv");
  if (!ma || !mb || !any_value(*ma, "mean_flow_velocity_m_per_s") || !any_value(*mb, "mean_flow_velocity_m_per_s")) {
    return std::nullopt;
  }
  ma->index("time_s");
  mb->index("time_s");
  std::string s;
  s += "# Fig. 12: mean flow velocity vs time of two runs, from their mean_velocity.csv.\n";
  s += p.paths("mean_velocity.csv");
  s += "set title " + quote("Fig. 12 - mean flow velocity vs time: " + p.versus) + "\n";
  s += "set xlabel 'time t (s)'\n";
  s += "set ylabel 'mean flow velocity (m/s)'\n";
  s += top_left_key(2, height);
  s += "plot data_a using 'time_s':'mean_flow_velocity_m_per_s' with lines lw 2 lc rgb '#0044aa' title " +
       quote(p.name_a) + ", \\\n     data_b using 'time_s':'mean_flow_velocity_m_per_s' with lines lw 2 dt 1 "
       "lc rgb '#cc3311' title " + quote(p.name_b) + "\n";
  return GnuplotFigure{"comparison_mean_velocity", s};
}

// The head's lines of both runs: initial and final of each.
struct HeadLines {
  LineFit initial_a, initial_b, final_a, final_b;
  // Runs on the paper's slope start from one state; a second initial line only when they differ.
  bool same_start() const {
    return drawable(initial_b) &&
           std::abs(initial_b.intercept - initial_a.intercept) <= 1e-9 * std::abs(initial_a.intercept) &&
           std::abs(initial_b.slope - initial_a.slope) <= 1e-9 * std::abs(initial_a.slope) + 1e-15;
  }
};

// The constants the lines are drawn from, each with the run it belongs to.
std::string head_line_variables(const RunPair& p, const HeadLines& l, bool second_initial) {
  const LineFit &ia = l.initial_a, &ib = l.initial_b, &fa = l.final_a, &fb = l.final_b;
  std::string s;
  s += "a_initial = " + number(ia.intercept) + "; b_initial = " + number(ia.slope) + "  # m, m per rank, " +
       p.name_a + "\n";
  if (second_initial) {
    s += "a_initial_b = " + number(ib.intercept) + "; b_initial_b = " + number(ib.slope) + "  # m, m per rank, " +
         p.name_b + "\n";
  }
  s += "a_final_a = " + number(fa.intercept) + "; b_final_a = " + number(fa.slope) + "  # m, m per rank, " +
       p.name_a + "\n";
  s += "a_final_b = " + number(fb.intercept) + "; b_final_b = " + number(fb.slope) + "  # m, m per rank, " +
       p.name_b + "\n";
  return s;
}

std::string head_lines_plot(const RunPair& p, const HeadLines& l, bool same_start, bool second_initial) {
  std::string s;
  s += "plot a_initial + b_initial * x with lines dt 2 lw 2 lc rgb '#333333' title " +
       quote(head_line_title(same_start ? "initial (both runs)" : "initial, " + p.name_a, l.initial_a));
  if (second_initial) {
    s += ", \\\n     a_initial_b + b_initial_b * x with lines dt 3 lw 2 lc rgb '#777777' title " +
         quote(head_line_title("initial, " + p.name_b, l.initial_b));
  }
  s += ", \\\n     a_final_a + b_final_a * x with lines lw 2 lc rgb '#0044aa' title " +
       quote(head_line_title("final, " + p.name_a, l.final_a));
  s += ", \\\n     a_final_b + b_final_b * x with lines lw 2 lc rgb '#cc3311' title " +
       quote(head_line_title("final, " + p.name_b, l.final_b));
  return s + "\n";
}

std::optional<GnuplotFigure> head_radii_comparison(const RunPair& p) {
  const std::optional<CsvTable> ra = read_if_present(p.a.dir / "head_radii.csv");
  const std::optional<CsvTable> rb = read_if_present(p.b.dir / "head_radii.csv");
  if (!ra || !rb) return std::nullopt;
  HeadLines l;
  l.initial_a = head_line(p.a, *ra, "initial", "radius_initial_m");
  l.initial_b = head_line(p.b, *rb, "initial", "radius_initial_m");
  l.final_a = head_line(p.a, *ra, "final", "radius_final_m");
  l.final_b = head_line(p.b, *rb, "final", "radius_final_m");
  if (!drawable(l.initial_a) || !drawable(l.final_a) || !drawable(l.final_b)) return std::nullopt;
  const bool same_start = l.same_start();
  const bool second_initial = !same_start && drawable(l.initial_b);
  std::string s;
  s += "# Fig. 31: least-squares lines radius = a + b rank of the particles nearest the head, initially\n";
  s += "# and at the end of both runs (from summary.json analysis.segregation, else fitted to\n";
  s += "# head_radii.csv). data_a and data_b are not drawn; to show the radii as well add e.g.\n";
  s += "#   data_b using 'rank':'radius_final_m' with points pt 7 lc rgb '#cc3311' notitle\n";
  s += p.paths("head_radii.csv");
  s += "n_head = " + number(std::max(max_rank(*ra), max_rank(*rb))) + "\n";
  s += head_line_variables(p, l, second_initial);
  s += "set title " + quote("Fig. 31 - radius vs rank from the head, regression lines: " + p.versus) + "\n";
  s += "set xlabel 'rank from the head (1 = front)'\n";
  s += "set ylabel 'particle radius (m)'\n";
  s += "set xrange [0:n_head + 1]\n";
  s += "set key below Left reverse\n";
  s += head_lines_plot(p, l, same_start, second_initial);
  return GnuplotFigure{"comparison_head_radii", s};
}

std::optional<GnuplotFigure> scattering_comparison(const RunPair& p, int height) {
  const std::optional<CsvTable> sa = read_if_present(p.a.dir / "flow_metrics.csv");
  const std::optional<CsvTable> sb = read_if_present(p.b.dir / "flow_metrics.csv");
  if (!sa || !sb || !any_value(*sa, "isolated") || !any_value(*sb, "isolated")) return std::nullopt;
  sa->index("time_s");
  sb->index("time_s");
  std::string s;
  s += "# Scattering: isolated particles (farther than their own diameter from every other particle and\n";
  s += "# from the bed) vs time, from flow_metrics.csv.\n";
  s += p.paths("flow_metrics.csv");
  s += "set title " + quote("scattering - isolated particles vs time: " + p.versus) + "\n";
  s += "set xlabel 'time t (s)'\n";
  s += "set ylabel 'isolated particles (count)'\n";
  s += "set yrange [0:*]\n";
  s += top_left_key(2, height);
  s += "plot data_a using 'time_s':'isolated' with lines lw 2 lc rgb '#0044aa' title " + quote(p.name_a) +
       ", \\\n     data_b using 'time_s':'isolated' with lines lw 2 lc rgb '#cc3311' title " + quote(p.name_b) + "\n";
  return GnuplotFigure{"comparison_scattering", s};
}

}  // namespace

std::vector<PlotResult> plot_comparison(const std::string& run_a, const std::string& run_b,
                                        const std::string& out_dir, int width, int height) {
  check_plot_size(width, height);
  const RunPair pair = load_pair(run_a, run_b, out_dir);
  std::vector<GnuplotFigure> figures;
  auto add = [&](std::optional<GnuplotFigure> f) {
    if (f) figures.push_back(std::move(*f));
  };
  add(mean_velocity_comparison(pair, height));
  add(head_radii_comparison(pair));
  add(scattering_comparison(pair, height));
  if (figures.empty()) return {};
  return render_gnuplot_all(pair.plots_dir, figures, width, height);
}

}  // namespace debrisbox
