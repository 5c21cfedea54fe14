#include "app/sweep/sweep_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <set>

namespace debrisbox {

namespace {

using gnuplot::number;
using gnuplot::quote;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A figure's x axis: one swept parameter, or the seed (parameter < 0).
struct Axis {
  std::string label;
  int parameter = -1;
  bool numeric = true, log = false;
  std::vector<std::string> ticks = {};  // a non-numeric parameter's values, at x = 0, 1, ...
};

struct Point {
  double x = 0.0;
  std::vector<double> ys;
};

struct Curve {
  std::string key;            // the other swept values, "" when there are none
  std::vector<Point> points;  // by x
};

bool parse_number(const std::string& text, double& value) {
  const char* begin = text.c_str();
  char* end = nullptr;
  value = std::strtod(begin, &end);
  return end != begin && *end == '\0' && std::isfinite(value);
}

Axis parameter_axis(const SweepParameter& p, int k) {
  Axis a{p.label(), k};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, x = 0.0;
  for (const std::string& v : p.values) {
    a.numeric = a.numeric && parse_number(v, x);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (a.numeric) a.log = lo > 0.0 && hi >= 20.0 * lo;
  if (!a.numeric) a.ticks = p.values;
  return a;
}

double x_of(const Axis& a, const std::vector<SweepParameter>& parameters, const SweepResult& r) {
  if (a.parameter < 0) return r.seed ? static_cast<double>(*r.seed) : kNaN;
  const std::size_t i = r.run.values[static_cast<std::size_t>(a.parameter)];
  double x = static_cast<double>(i);
  if (a.numeric) parse_number(parameters[static_cast<std::size_t>(a.parameter)].values[i], x);
  return x;
}

std::string curve_key(const Axis& a, const std::vector<SweepParameter>& parameters, const SweepResult& r) {
  std::string key;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    if (static_cast<int>(k) == a.parameter || parameters[k].values.size() < 2) continue;
    key += (key.empty() ? "" : ", ") + parameters[k].label() + " = " + parameters[k].values[r.run.values[k]];
  }
  return key;
}

std::vector<Curve> curves_of(const Axis& a, const std::vector<SweepParameter>& parameters,
                             const std::vector<SweepResult>& results, const std::string& headline) {
  std::vector<Curve> curves;
  for (const SweepResult& r : results) {
    const double x = x_of(a, parameters, r), y = r.done() ? headline_value(r, headline) : kNaN;
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    const std::string key = curve_key(a, parameters, r);
    auto c = std::find_if(curves.begin(), curves.end(), [&](const Curve& c) { return c.key == key; });
    if (c == curves.end()) c = curves.insert(curves.end(), Curve{key, {}});
    auto p = std::find_if(c->points.begin(), c->points.end(), [&](const Point& p) { return p.x == x; });
    if (p == c->points.end()) p = c->points.insert(c->points.end(), Point{x, {}});
    p->ys.push_back(y);
  }
  for (Curve& c : curves) {
    std::sort(c.points.begin(), c.points.end(), [](const Point& p, const Point& q) { return p.x < q.x; });
  }
  return curves;
}

// At least two finished runs, and not all with the same value.
bool varies(const std::vector<SweepResult>& results, const std::string& headline) {
  std::set<double> values;
  for (const SweepResult& r : results) {
    const double y = r.done() ? headline_value(r, headline) : kNaN;
    if (std::isfinite(y)) values.insert(y);
  }
  return values.size() >= 2;
}

double mean(const std::vector<double>& ys) { return std::accumulate(ys.begin(), ys.end(), 0.0) / static_cast<double>(ys.size()); }

double sample_sd(const std::vector<double>& ys) {
  if (ys.size() < 2) return 0.0;
  const double m = mean(ys);
  double s = 0.0;
  for (const double y : ys) s += (y - m) * (y - m);
  return std::sqrt(s / static_cast<double>(ys.size() - 1));
}

// The curve's means and every run's value, as two datablocks.
std::string datablocks(const Curve& c, std::size_t i) {
  const std::string n = std::to_string(i + 1);
  std::string b = "$mean" + n + " << EOD\n# x, mean, sample standard deviation, runs\n";
  for (const Point& p : c.points) {
    b += number(p.x) + "," + number(mean(p.ys)) + "," + number(sample_sd(p.ys)) + "," + std::to_string(p.ys.size()) + "\n";
  }
  b += "EOD\n$runs" + n + " << EOD\n# x, one run's value\n";
  for (const Point& p : c.points) {
    for (const double y : p.ys) b += number(p.x) + "," + number(y) + "\n";
  }
  return b + "EOD\n";
}

std::string axis_settings(const Axis& a) {
  std::string b = "set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08\n";
  if (a.log) b += "set logscale x\n";
  if (!a.numeric) {
    b += "set xtics (";
    for (std::size_t i = 0; i < a.ticks.size(); ++i) b += (i ? ", " : "") + quote(a.ticks[i]) + " " + std::to_string(i);
    b += ")\nset xrange [-0.5:" + number(static_cast<double>(a.ticks.size()) - 0.5) + "]\n";
  }
  return b;
}

std::string plot_command(const std::vector<Curve>& curves, const std::string& headline, bool spread) {
  std::string b = "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const std::string n = std::to_string(i + 1), lc = " lc " + n;
    const std::string title = curves[i].key.empty() ? (spread ? "mean ± 1 sd over the seeds" : headline)
                                                    : curves[i].key + (spread ? " (mean ± 1 sd)" : "");
    b += std::string(i ? ", \\\n     " : "") + "$mean" + n +
         (spread ? " using 1:2:3 with yerrorlines" : " using 1:2 with linespoints") + lc + " lw 2 pt 7 title " + quote(title);
    if (spread) b += ", \\\n     $runs" + n + " using 1:2 with points" + lc + " pt 6 ps 0.7 " + (i ? "notitle" : "title 'each run'");
  }
  return b + "\n";
}

// Against the seed (nothing swept): every run as a point, with the mean and ± one sample standard deviation
// over all of them as lines (the seeds have no order a line between them would mean).
std::string seed_figure(const std::vector<Curve>& curves, const std::string& headline) {
  std::vector<double> all;
  for (const Curve& c : curves) {
    for (const Point& p : c.points) all.insert(all.end(), p.ys.begin(), p.ys.end());
  }
  std::string b = "set xtics 1\nm = " + number(mean(all)) + "  # the mean over the seeds\nsd = " +
                  number(sample_sd(all)) + "  # their sample standard deviation\n";
  for (std::size_t i = 0; i < curves.size(); ++i) b += datablocks(curves[i], i);
  b += "plot $mean1 using 1:2 with points lc 1 pt 7 ps 1.2 title " + quote(headline + " of each seed") +
       ", \\\n     m with lines lc 2 lw 2 title sprintf('mean %.4g', m), \\\n"
       "     m - sd with lines lc 2 dt 2 title sprintf('± 1 sd (%.3g, %d seeds)', sd, " + std::to_string(all.size()) +
       "), \\\n     m + sd with lines lc 2 dt 2 notitle\n";
  return b;
}

std::string figure_body(const std::string& scene, const Axis& a, const std::string& headline,
                        const std::vector<Curve>& curves, int seeds) {
  if (a.parameter < 0) {
    return "set title " + quote(headline + " vs seed (" + scene + ", " + std::to_string(seeds) + " seeds)") +
           "\nset xlabel " + quote("seed of the chain root's generator") + "\nset ylabel " + quote(headline) + "\n" +
           axis_settings(a) + "set key below Left reverse\n" + seed_figure(curves, headline);
  }
  bool spread = false;
  for (const Curve& c : curves) {
    for (const Point& p : c.points) spread = spread || p.ys.size() > 1;
  }
  std::string b = "set title " + quote(headline + " vs " + a.label + " (" + scene + ", " + std::to_string(seeds) +
                                       (seeds == 1 ? " seed" : " seeds") + " per point)") + "\n";
  b += "set xlabel " + quote(a.label) + "\nset ylabel " + quote(headline) + "\n";
  b += axis_settings(a);
  b += "set key below Left reverse\n";
  for (std::size_t i = 0; i < curves.size(); ++i) b += datablocks(curves[i], i);
  return b + plot_command(curves, headline, spread);
}

// `s` as part of a file name: letters, digits, '.', '-'; other runs of characters become one '_'.
std::string file_part(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-';
    if (keep) out += c;
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  while (!out.empty() && out.front() == '.') out.erase(0, 1);
  return out.empty() ? std::string("value") : out;
}

std::vector<Axis> axes(const std::vector<SweepParameter>& parameters, int seeds) {
  std::vector<Axis> out;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    if (parameters[k].values.size() > 1) out.push_back(parameter_axis(parameters[k], static_cast<int>(k)));
  }
  if (out.empty() && seeds > 1) out.push_back(Axis{"seed"});
  return out;
}

}  // namespace

std::vector<GnuplotFigure> sweep_figures(const std::string& scene, const std::vector<SweepParameter>& parameters,
                                         const std::vector<SweepResult>& results, int seeds) {
  std::vector<GnuplotFigure> figures;
  std::set<std::string> names;
  for (const Axis& a : axes(parameters, seeds)) {
    for (const std::string& headline : headline_columns(results)) {
      if (!varies(results, headline)) continue;
      std::string name = file_part(headline) + "_vs_" + file_part(a.label);
      for (int k = 2; names.count(name); ++k) name = file_part(headline) + "_vs_" + file_part(a.label) + "_" + std::to_string(k);
      names.insert(name);
      figures.push_back({name, figure_body(scene, a, headline, curves_of(a, parameters, results, headline), seeds)});
    }
  }
  return figures;
}

std::vector<PlotResult> plot_sweep(const std::filesystem::path& plots_dir, const std::string& scene,
                                   const std::vector<SweepParameter>& parameters,
                                   const std::vector<SweepResult>& results, int seeds) {
  const std::vector<GnuplotFigure> figures = sweep_figures(scene, parameters, results, seeds);
  if (figures.empty()) return {};
  return render_gnuplot_all(plots_dir, figures, 800, 500);
}

}  // namespace debrisbox
