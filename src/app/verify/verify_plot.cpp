#include "app/verify/verify_plot.h"

#include <cmath>

#include "app/verify/verify_stats.h"

namespace debrisbox {

namespace {

using gnuplot::number;
using gnuplot::quote;

// A label without the characters that would end a datablock cell.
std::string cell_text(const std::string& s) {
  std::string out;
  for (const char c : s) out += (c == ',' || c == '"' || c == '\n') ? ' ' : c;
  return out;
}

// x (largest error in seed spreads), y (CPU time), the variant, within (1/0), kind (0 variant, 1 median).
std::string datablock(const SceneStudy& s, std::size_t i) {
  std::string b = "$scene" + std::to_string(i + 1) + " << EOD\n# largest error (seed spreads), CPU time (s), variant, "
                  "within the criterion, perturbations' median\n";
  for (std::size_t k = 0; k < s.verdicts.size(); ++k) {
    const VariantVerdict& v = s.verdicts[k];
    const bool median = k + 1 == s.verdicts.size();
    const double x = v.largest_seed_error, y = v.cpu_s;
    b += number(std::isfinite(x) ? x : NAN) + "," + number(y > 0 ? y : NAN) + "," + cell_text(v.name) + "," +
         (v.within ? "1" : "0") + "," + (median ? "1" : "0") + "\n";
  }
  return b + "EOD\n";
}

std::string plot_lines(const SceneStudy& s, std::size_t i) {
  const std::string d = "$scene" + std::to_string(i + 1), lc = " lc " + std::to_string(i + 1);
  return d + " using 1:(($4 == 1 && $5 == 0) ? $2 : NaN) with points" + lc + " pt 7 ps 1.5 title " +
         quote(s.name + ": within the criterion") + ", \\\n     " + d +
         " using 1:(($4 == 0 && $5 == 0) ? $2 : NaN) with points" + lc + " pt 6 ps 1.5 title " +
         quote(s.name + ": not within") + ", \\\n     " + d + " using 1:($5 == 1 ? $2 : NaN) with points" + lc +
         " pt 2 ps 1.5 title " + quote(s.name + ": perturbations' median (chaos alone)") + ", \\\n     " + d +
         " using 1:2:3 with labels left offset 0.8,0.4 font 'Sans,8' tc lt " + std::to_string(i + 1) + " notitle";
}

}  // namespace

std::string frontier_figure(const std::vector<SceneStudy>& studies) {
  const std::string count = std::to_string(studies.size()) + (studies.size() == 1 ? " scene" : " scenes");
  const std::string third = number(kSeedTolerance);
  std::string b = "set title " + quote("debrisbox verify: CPU time against the largest error (" + count + ")") + "\n";
  b += "set xlabel " + quote("largest |variant - reference| over the headline quantities, in seed spreads") + "\n";
  b += "set ylabel " + quote("CPU time of the run (s)") + "\nset logscale y\nset xrange [0:*]\n";
  b += "set offsets 0, graph 0.15, graph 0.1, graph 0.1\nset key below Left reverse\n";
  b += "set arrow from " + third + ", graph 0 to " + third + ", graph 1 nohead dt 2 lc 'grey40'\n";
  b += "set label " + quote("1/3 seed spread") + " at " + third + ", graph 0.97 left offset 0.5,0 font 'Sans,9'\n";
  for (std::size_t i = 0; i < studies.size(); ++i) b += datablock(studies[i], i);
  b += "plot ";
  for (std::size_t i = 0; i < studies.size(); ++i) b += std::string(i ? ", \\\n     " : "") + plot_lines(studies[i], i);
  return b + "\n";
}

PlotResult plot_frontier(const std::filesystem::path& plots_dir, const std::vector<SceneStudy>& studies) {
  return render_gnuplot(plots_dir.string(), "frontier", frontier_figure(studies), 900, 560);
}

}  // namespace debrisbox
