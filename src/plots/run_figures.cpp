// The figures of one run (plot_run in plots/plot_figures.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/format.h"
#include "plots/figure_inputs.h"
#include "plots/gnuplot.h"
#include "plots/lesson_figure.h"
#include "plots/plot_figures.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

using gnuplot::number;
using gnuplot::quote;
using gnuplot::top_left_key;

std::optional<GnuplotFigure> mean_velocity_figure(const RunFolder& run, int height) {
  const std::optional<CsvTable> t = read_if_present(run.dir / "mean_velocity.csv");
  if (!t || !any_value(*t, "mean_flow_velocity_m_per_s")) return std::nullopt;
  t->index("time_s");
  const bool head = t->has("head_sample_mean_velocity_m_per_s") &&
                    any_value(*t, "head_sample_mean_velocity_m_per_s", "head_sample_count");
  const std::string fig = run.deposition ? "Fig. 24" : "Fig. 12";
  std::string b;
  b += "# " + fig + ": mean flow velocity" + (head ? " and head-sample mean velocity" : "") +
       " vs time, from mean_velocity.csv\n";
  b += "data = " + quote("../mean_velocity.csv") + "\n";
  b += "set title " + quote(fig + " - mean flow velocity" + (head ? " and head-sample mean velocity" : "") +
                           " vs time (" + run.scene + ")") + "\n";
  b += "set xlabel 'time t (s)'\n";
  b += "set ylabel 'mean flow velocity (m/s)'\n";
  b += top_left_key(head ? 2 : 1, height);
  b += "plot data using 'time_s':'mean_flow_velocity_m_per_s' with lines lw 2 lc rgb '#0044aa' title "
       "'mean flow velocity, whole flow'";
  if (head) {
    // Rows without a head sample (before the head reaches the sampling window) are not zeros.
    b += ", \\\n     data using 'time_s':(column('head_sample_count') > 0 ? "
         "column('head_sample_mean_velocity_m_per_s') : NaN) with linespoints lw 2 pt 7 ps 0.4 "
         "lc rgb '#cc3311' title 'head-sample mean velocity'";
  }
  b += "\n";
  return GnuplotFigure{"mean_velocity", b};
}

// ---------------------------------------------------------------------------------------------
// Velocity profiles

struct ProfileFit {
  double surface_velocity = NAN;  // u_s, m/s
  double depth = NAN;             // h, m (fitted; the section's top in runs before the depth was fitted)
  double r_squared = NAN;         // NaN in runs before R^2 was reported
};
using ProfileFits = std::vector<std::pair<double, ProfileFit>>;  // by time, s

// A profile time and which kinds of layer it has points of: a plot element without points makes gnuplot
// warn, so the elements are written only for what is there.
struct ProfileTime {
  double time = 0.0;
  bool fitted = false;  // layers used by the fit (every occupied layer, in runs without the `fitted` column)
  bool sparse = false;  // occupied layers below the minimum count, left out of the fit
};

// Profile times in file order, keeping only those with an occupied layer.
std::vector<ProfileTime> profile_times(const CsvTable& t) {
  const std::vector<double> time = t.values("time_s");
  const std::vector<double> u = t.values("u_mean_m_per_s");
  const std::vector<double> count = t.values("count");
  const std::vector<double> fitted = t.has("fitted") ? t.values("fitted") : std::vector<double>(time.size(), 1.0);
  t.index("z_mid_m");
  std::vector<ProfileTime> times;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]) || !(count[i] > 0) || !std::isfinite(u[i])) continue;
    auto at = std::find_if(times.begin(), times.end(), [&](const ProfileTime& p) { return std::abs(p.time - time[i]) < 1e-6; });
    if (at == times.end()) at = times.insert(times.end(), ProfileTime{time[i]});
    (fitted[i] == 1.0 ? at->fitted : at->sparse) = true;
  }
  return times;
}

// The Takahashi fits from profile_fits.csv, else from the summary.
ProfileFits profile_fits(const RunFolder& run) {
  ProfileFits fits;
  if (const std::optional<CsvTable> f = read_if_present(run.dir / "profile_fits.csv")) {
    const std::vector<double> ft = f->values("time_s");
    const std::vector<double> us = f->values("surface_velocity_m_per_s");
    const std::vector<double> h = f->values(f->has("takahashi_depth_m") ? "takahashi_depth_m" : "depth_m");
    const std::vector<double> r2 = f->has("r_squared") ? f->values("r_squared") : std::vector<double>(ft.size(), NAN);
    for (std::size_t i = 0; i < ft.size(); ++i) fits.push_back({ft[i], {us[i], h[i], r2[i]}});
  } else if (const nlohmann::json* p = json_at(run.summary, {"analysis", "profiles"}); p && p->is_array()) {
    for (const nlohmann::json& e : *p) {
      const bool fitted_depth = json_at(e, {"takahashi_depth_m"}) != nullptr;
      fits.push_back({number_at(e, {"time"}),
                      {number_at(e, {"surface_velocity_m_per_s"}),
                       number_at(e, {fitted_depth ? "takahashi_depth_m" : "depth_m"}), number_at(e, {"r_squared"})}});
    }
  }
  return fits;
}

std::optional<ProfileFit> fit_at(const ProfileFits& fits, double when) {
  for (const auto& [ft, fit] : fits) {
    if (std::abs(ft - when) < 1e-6 && std::isfinite(fit.surface_velocity) && fit.depth > 0) return fit;
  }
  return std::nullopt;
}

// "t1 = ...; us1 = ...; h1 = ...; r2_1 = ..." per profile time.
std::string profile_variables(const std::vector<ProfileTime>& times, const ProfileFits& fits) {
  std::string b;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string i = std::to_string(k + 1);
    b += "t" + i + " = " + number(times[k].time);
    if (const std::optional<ProfileFit> fit = fit_at(fits, times[k].time)) {
      b += "; us" + i + " = " + number(fit->surface_velocity) + "; h" + i + " = " + number(fit->depth) + "; r2_" +
           i + " = " + number(fit->r_squared) + "  # s, m/s, m, -";
    } else {
      b += "  # s (no Takahashi fit at this time)";
    }
    b += "\n";
  }
  return b;
}

// The key's title of time i: the fit's numbers, or why there is none.
std::string profile_title(const std::string& i, bool fitted, bool with_r2) {
  if (!fitted) return "sprintf('t = %g s  (no fit: too few layers of enough particles)', t" + i + ")";
  if (!with_r2) return "sprintf('t = %g s  (u_s = %.1f m/s, h = %.2f m)', t" + i + ", us" + i + ", h" + i + ")";
  return "sprintf('t = %g s  (u_s = %.1f m/s, h = %.2f m, R² = %.2f)', t" + i + ", us" + i + ", h" + i + ", r2_" + i +
         ")";
}

// The plot elements of time i: fitted layers as filled points with their spread u ± std (x error bars),
// layers left out as open points, and the fitted line from the bed to h.
std::vector<std::string> profile_elements(const std::string& i, const ProfileTime& when, bool fitted, bool with_spread,
                                          bool with_r2) {
  const std::string lt = " lt " + i;
  const std::string at = "abs(column('time_s') - t" + i + ") < 1e-6 && column('count') > 0";
  std::vector<std::string> e;
  std::string title = " title " + profile_title(i, fitted, with_r2);
  if (when.fitted) {
    const std::string fitted_layer = with_spread ? " && column('fitted') == 1" : "";
    e.push_back("data using (" + at + fitted_layer + " ? column('u_mean_m_per_s') : NaN):'z_mid_m'" +
                (with_spread ? ":(column('count') > 1 ? column('u_std_m_per_s') : 0) with xerrorbars" : " with points") +
                lt + " pt 7 ps 1.1" + title);
    title = " notitle";
  }
  if (when.sparse) {
    e.push_back("data using (" + at + " && column('fitted') == 0 ? column('u_mean_m_per_s') : NaN):'z_mid_m' with points" +
                lt + " pt 6 ps 1.1" + title);
  }
  if (fitted) {
    e.push_back("[z=0:h" + i + "] '+' using (takahashi(z, us" + i + ", h" + i + ")):(z) with lines" + lt +
                " lw 2 notitle");
  }
  return e;
}

// The points of each time and, where there is a fit, its line; then the key's legend of the symbols.
std::string profile_plot(const std::vector<ProfileTime>& times, const ProfileFits& fits, bool with_spread,
                         bool with_r2, int min_count) {
  std::vector<std::string> parts;
  bool any_fit = false, any_sparse = false;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const bool fitted = fit_at(fits, times[k].time).has_value();
    any_fit = any_fit || fitted;
    any_sparse = any_sparse || times[k].sparse;
    for (std::string& e : profile_elements(std::to_string(k + 1), times[k], fitted, with_spread, with_r2)) {
      parts.push_back(std::move(e));
    }
  }
  const std::string n = min_count > 0 ? std::to_string(min_count) : std::string("the minimum of");
  if (with_spread) {
    parts.push_back("keyentry with xerrorbars pt 7 lc 'black' title 'filled: layer mean u ± standard deviation, "
                    "layers of >= " + n + " particles (fitted)'");
  }
  if (any_sparse) parts.push_back("keyentry with points pt 6 lc 'black' title 'open: layers of fewer particles (not fitted)'");
  if (any_fit) parts.push_back("keyentry with lines lc 'black' lw 2 title 'lines: Takahashi fit'");
  std::string b = "plot ";
  for (std::size_t k = 0; k < parts.size(); ++k) b += (k ? ", \\\n     " : "") + parts[k];
  return b + "\n";
}

std::optional<GnuplotFigure> velocity_profiles_figure(const RunFolder& run, int height) {
  const std::optional<CsvTable> t = read_if_present(run.dir / "velocity_profiles.csv");
  if (!t) return std::nullopt;
  const std::vector<ProfileTime> times = profile_times(*t);
  if (times.empty()) return std::nullopt;
  const ProfileFits fits = profile_fits(run);
  const bool any_fit =
      std::any_of(times.begin(), times.end(), [&](const ProfileTime& p) { return fit_at(fits, p.time).has_value(); });
  const bool any_sparse = std::any_of(times.begin(), times.end(), [](const ProfileTime& p) { return p.sparse; });
  // Runs before the per-layer spread: points only.
  const bool with_spread = t->has("u_std_m_per_s") && t->has("fitted");
  const bool with_r2 = std::any_of(fits.begin(), fits.end(), [](const auto& f) { return std::isfinite(f.second.r_squared); });
  int min_count = 0;
  if (const std::optional<CsvTable> f = read_if_present(run.dir / "profile_fits.csv"); f && f->has("min_layer_count")) {
    const std::vector<double> m = f->values("min_layer_count");
    if (!m.empty() && std::isfinite(m.front())) min_count = static_cast<int>(m.front());
  }

  const std::string fig = run.deposition ? "Figs 22, 23" : "Figs 5, 6";
  std::string b;
  b += "# " + fig + ": flow velocity vs height above the bed at each profile time (points, from\n";
  b += "# velocity_profiles.csv: filled the layers fitted, with u +- the layer's standard deviation; open the\n";
  b += "# layers of too few particles) and the fitted Takahashi profile (lines)\n";
  b += "#   u(z) = u_s (1 - (1 - z/h)^1.5), u_s, h and R^2 per time from profile_fits.csv.\n";
  b += "data = " + quote("../velocity_profiles.csv") + "\n";
  b += "takahashi(z, us, h) = us * (1 - (1 - z/h)**1.5)\n";
  b += profile_variables(times, fits);
  b += "set title " + quote(fig + " - velocity vs height above the bed with Takahashi fits (" + run.scene + ")") +
       "\n";
  b += "set xlabel 'flow velocity u (m/s)'\n";
  b += "set ylabel 'height above the bed z (m)'\n";
  b += "set yrange [0:*]\n";
  b += "set samples 200\n";
  b += "set errorbars small\n";
  const int legend = (with_spread ? 1 : 0) + (any_sparse ? 1 : 0) + (any_fit ? 1 : 0);
  b += top_left_key(static_cast<int>(times.size()) + legend, height);
  b += profile_plot(times, fits, with_spread, with_r2, min_count);
  return GnuplotFigure{"velocity_profiles", b};
}

// ---------------------------------------------------------------------------------------------
// Walls

// wall_<name>.csv (totals) and wall_<name>_runup.csv, told apart by their headers rather than by
// the file name, which a wall's own name could make ambiguous.
struct WallFiles {
  fs::path totals;
  fs::path runup;
};

std::map<std::string, WallFiles> wall_files(const fs::path& dir) {
  std::map<std::string, WallFiles> walls;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("wall_", 0) == 0 && e.path().extension() == ".csv") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files) {
    const std::string stem = p.stem().string().substr(5);
    const std::vector<std::string> cols = read_csv_columns(p);
    auto has = [&](const char* c) { return std::find(cols.begin(), cols.end(), c) != cols.end(); };
    if (has("normal_force_mean_N_per_m")) {
      walls[stem].totals = p;
    } else if (has("max_runup_m") && stem.size() > 6 && stem.ends_with("_runup")) {
      walls[stem.substr(0, stem.size() - 6)].runup = p;
    }
  }
  return walls;
}

// The design estimate's numbers as script variables (summary.json analysis.wall_design_estimates.<wall>),
// and the label and key title that show them; empty without an estimate.
struct DesignEstimateText {
  std::string variables, label, title;
  double label_lines = 1;  // the label sits this many lines above the design line (it is centred on its anchor)
};

DesignEstimateText design_estimate_text(const RunFolder& run, const std::string& wall) {
  DesignEstimateText t;
  const auto at = [&](const char* key) { return number_at(run.summary, {"analysis", "wall_design_estimates", wall.c_str(), key}); };
  const double design = at("design_force_N_per_m");
  if (!std::isfinite(design)) return t;
  const std::string from = "  # summary.json analysis.wall_design_estimates." + wall + ".";
  t.variables = "F_design = " + number(design / 1e6) + "  # MN/m: summary.json analysis.wall_design_estimates." +
                wall + ".design_force_N_per_m / 1e6\n";
  t.label = "sprintf('design estimate F = %.2f MN/m', F_design)";
  t.title = "'design estimate F = alpha rho v^2 h'";
  const double v = at("upstream_velocity_m_per_s"), h = at("upstream_depth_m"), c = at("solid_fraction");
  if (std::isfinite(v) && std::isfinite(h) && std::isfinite(c)) {
    t.variables += "v_design = " + number(v) + "; h_design = " + number(h) + "; c_design = " + number(c) + from +
                   "upstream_velocity_m_per_s, upstream_depth_m, solid_fraction\n";
    // The dense core 15 m upstream's numbers; a longer title makes gnuplot warn that it cannot fit the key.
    t.title = "sprintf('design estimate F = alpha rho v^2 h: v = %.1f m/s, h = %.2f m, c = %.2f', v_design, h_design, "
              "c_design)";
  }
  const double peak = at("peak_to_design"), mean = at("mean_after_impact_to_design"), when = at("time");
  if (std::isfinite(peak) && std::isfinite(mean) && std::isfinite(when)) {
    t.variables += "peak_to_F = " + number(peak) + "; mean_to_F = " + number(mean) + "; t_design = " + number(when) +
                   from + "peak_to_design, mean_after_impact_to_design, time\n";
    // Two lines (a double-quoted format, for the \n): one would run across the curves.
    t.label = "sprintf(\"design estimate F = %.2f MN/m (at t = %.2f s)\\nmeasured: peak = %.1f F, mean after impact "
              "= %.1f F\", F_design, t_design, peak_to_F, mean_to_F)";
    t.label_lines = 2;
  }
  return t;
}

GnuplotFigure wall_force_figure(const RunFolder& run, const std::string& wall, const fs::path& totals) {
  const DesignEstimateText design = design_estimate_text(run, wall);
  const bool with_design = !design.variables.empty();
  std::string b;
  b += "# Fig. 17: total normal force on wall " + wall + " per unit width, mean and peak over each\n";
  b += "# output interval, from " + totals.filename().string() + "; forces shown in MN/m.\n";
  b += "data = " + quote("../" + totals.filename().string()) + "\n";
  b += design.variables;
  b += "set title " + quote("Fig. 17 - total normal force on wall " + wall + " vs time (" + run.scene + ")") + "\n";
  b += "set xlabel 'time t (s)'\n";
  b += "set ylabel 'total normal force per unit width (MN/m)'\n";
  // Below: inside, the key would sit on the curves or on the design line.
  b += "set key below Left reverse\n";
  if (with_design) {
    // On an opaque box: a curve that crosses it must not hide the numbers.
    b += "set style textbox opaque noborder\n";
    b += "set label 1 " + design.label + " at graph 0.98, first F_design right offset 0," +
         format_double(0.8 * design.label_lines, "%.1f") + " front boxed\n";
  }
  b += "plot data using 'time_s':(column('normal_force_peak_N_per_m') / 1e6) with lines lw 1 "
       "lc rgb '#ee7733' title 'peak per interval', \\\n"
       "     data using 'time_s':(column('normal_force_mean_N_per_m') / 1e6) with lines lw 2 "
       "lc rgb '#0044aa' title 'mean per interval'";
  if (with_design) b += ", \\\n     F_design with lines dt 2 lw 2 lc 'black' title " + design.title;
  b += "\n";
  return {"wall_force_" + wall, b};
}

GnuplotFigure wall_moment_figure(const RunFolder& run, const std::string& wall, const fs::path& totals,
                                 int height) {
  std::string m;
  m += "# Fig. 18: base moment of wall " + wall + " per unit width, mean and peak over each output\n";
  m += "# interval, from " + totals.filename().string() + "; moments shown in MN m/m.\n";
  m += "data = " + quote("../" + totals.filename().string()) + "\n";
  m += "set title " + quote("Fig. 18 - base moment on wall " + wall + " vs time (" + run.scene + ")") + "\n";
  m += "set xlabel 'time t (s)'\n";
  m += "set ylabel 'base moment per unit width (MN·m/m)'\n";
  m += top_left_key(2, height);
  m += "plot data using 'time_s':(column('moment_peak_Nm_per_m') / 1e6) with lines lw 1 "
       "lc rgb '#ee7733' title 'peak per interval', \\\n"
       "     data using 'time_s':(column('moment_mean_Nm_per_m') / 1e6) with lines lw 2 "
       "lc rgb '#0044aa' title 'mean per interval'\n";
  return {"wall_moment_" + wall, m};
}

GnuplotFigure wall_runup_figure(const RunFolder& run, const std::string& wall, const fs::path& runup,
                                int height) {
  std::string b;
  b += "# Highest particle in contact with wall " + wall + ", measured along the wall, from\n";
  b += "# " + runup.filename().string() + ".\n";
  b += "data = " + quote("../" + runup.filename().string()) + "\n";
  b += "set title " + quote("run-up along wall " + wall + " vs time (" + run.scene + ")") + "\n";
  b += "set xlabel 'time t (s)'\n";
  b += "set ylabel 'max run-up height along the wall (m)'\n";
  b += "set yrange [0:*]\n";
  b += top_left_key(1, height);
  b += "plot data using 'time_s':'max_runup_m' with lines lw 2 lc rgb '#0044aa' title 'max run-up'\n";
  return {"wall_runup_" + wall, b};
}

// Per wall: force and moment (Figs 17, 18) when its totals have a value, run-up when it has one.
std::vector<GnuplotFigure> wall_figures(const RunFolder& run, int height) {
  std::vector<GnuplotFigure> out;
  for (const auto& [wall, files] : wall_files(run.dir)) {
    if (!files.totals.empty()) {
      const CsvTable t = read_csv_table(files.totals);
      for (const char* c : {"time_s", "moment_mean_Nm_per_m", "moment_peak_Nm_per_m"}) t.index(c);
      if (any_value(t, "normal_force_mean_N_per_m") || any_value(t, "normal_force_peak_N_per_m")) {
        out.push_back(wall_force_figure(run, wall, files.totals));
        out.push_back(wall_moment_figure(run, wall, files.totals, height));
      }
    }
    if (!files.runup.empty()) {
      const CsvTable r = read_csv_table(files.runup);
      r.index("time_s");
      if (any_value(r, "max_runup_m")) out.push_back(wall_runup_figure(run, wall, files.runup, height));
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Segregation

std::optional<GnuplotFigure> passes_figure(const RunFolder& run) {
  const std::optional<CsvTable> t = read_if_present(run.dir / "passes_by_radius.csv");
  if (!t || !any_value(*t, "mean_passes")) return std::nullopt;
  t->index("radius_lo_m");
  t->index("radius_hi_m");
  std::string b;
  b += "# Fig. 26: mean passes per class of initial radius, from passes_by_radius.csv. A particle's\n";
  b += "# passes = particles it overtook - particles that overtook it; positive moved to the head.\n";
  b += "# Labels: particles in the class.\n";
  b += "data = " + quote("../passes_by_radius.csv") + "\n";
  b += "mid(dummy) = (column('radius_lo_m') + column('radius_hi_m')) / 2  # m, class centre\n";
  b += "set title " + quote("Fig. 26 - mean passes per radius class (" + run.scene + ")") + "\n";
  b += "set xlabel 'initial particle radius (m)'\n";
  b += "set ylabel 'mean passes (particles)'\n";
  b += "set style fill solid 0.6 border -1\n";
  b += "set xzeroaxis lt -1 lw 1\n";
  b += "set offsets 0, 0, graph 0.15, graph 0.08  # room for the key and the class-size labels\n";
  b += "set key top right Left reverse box opaque\n";
  b += "plot data using (mid(0)):'mean_passes':"
       "(column('radius_hi_m') - column('radius_lo_m')) with boxes lc rgb '#4477aa' "
       "title 'mean passes per radius class (> 0: towards the head)', \\\n"
       // The class sizes, above a bar that rises and below one that falls: a tall bar of a class
       // of five boulders means less than a short one of two hundred grains.
       "     data using (mid(0)):(column('mean_passes') >= 0 ? column('mean_passes') : NaN):"
       "(sprintf('n=%d', column('count'))) with labels offset 0,0.7 font ',8' notitle, \\\n"
       "     data using (mid(0)):(column('mean_passes') < 0 ? column('mean_passes') : NaN):"
       "(sprintf('n=%d', column('count'))) with labels offset 0,-0.7 font ',8' notitle\n";
  return GnuplotFigure{"passes", b};
}

// The plot command of head_radii: the points there are, and the lines that could be drawn.
std::string head_radii_plot(bool initial, bool final, const LineFit& li, const LineFit& lf) {
  std::vector<std::string> parts;
  if (initial) {
    parts.push_back("data using 'rank':'radius_initial_m' with points pt 6 ps 0.9 lc rgb '#777777' "
                    "title 'initial'");
  }
  if (final) {
    parts.push_back("data using 'rank':'radius_final_m' with points pt 7 ps 0.9 lc rgb '#cc3311' "
                    "title 'final'");
  }
  if (drawable(li)) {
    parts.push_back("a_initial + b_initial * x with lines dt 2 lw 2 lc rgb '#333333' title " +
                    quote(head_line_title("initial fit", li)));
  }
  if (drawable(lf)) {
    parts.push_back("a_final + b_final * x with lines lw 2 lc rgb '#cc3311' title " +
                    quote(head_line_title("final fit", lf)));
  }
  std::string b = "plot ";
  for (std::size_t k = 0; k < parts.size(); ++k) b += (k ? ", \\\n     " : "") + parts[k];
  return b + "\n";
}

std::optional<GnuplotFigure> head_radii_figure(const RunFolder& run) {
  const std::optional<CsvTable> t = read_if_present(run.dir / "head_radii.csv");
  if (!t) return std::nullopt;
  const bool initial = any_value(*t, "radius_initial_m");
  const bool final = any_value(*t, "radius_final_m");
  if (!initial && !final) return std::nullopt;
  const LineFit li = initial ? head_line(run, *t, "initial", "radius_initial_m") : LineFit{};
  const LineFit lf = final ? head_line(run, *t, "final", "radius_final_m") : LineFit{};
  std::string b;
  b += "# Figs 27-30: radius of the particles nearest the head vs their rank (1 = front), initially and\n";
  b += "# finally, from head_radii.csv, with least-squares lines radius = a + b rank (a, b from summary.json\n";
  b += "# analysis.segregation, else fitted to the CSV). b < 0: boulders concentrate in the head.\n";
  b += "data = " + quote("../head_radii.csv") + "\n";
  b += "n_head = " + number(max_rank(*t)) + "\n";
  if (drawable(li)) {
    b += "a_initial = " + number(li.intercept) + "; b_initial = " + number(li.slope) + "  # m, m per rank\n";
  }
  if (drawable(lf)) {
    b += "a_final = " + number(lf.intercept) + "; b_final = " + number(lf.slope) + "  # m, m per rank\n";
  }
  b += "set title " + quote("Figs 27-30 - particle radius vs rank from the head (" + run.scene + ")") + "\n";
  b += "set xlabel 'rank from the head (1 = front)'\n";
  b += "set ylabel 'particle radius (m)'\n";
  b += "set xrange [0:n_head + 1]\n";
  b += "set key below Left reverse  # no box: gnuplot 5.4 draws a boxed key below over the x label\n";
  b += head_radii_plot(initial, final, li, lf);
  return GnuplotFigure{"head_radii", b};
}

// ---------------------------------------------------------------------------------------------
// Conclusion (5): the head's overturning

// The counts panel's title: the turnover's two indices from the summary, when it has them.
std::string overturn_counts_title(const RunFolder& run) {
  const double c = number_at(run.summary, {"analysis", "head_overturn", "caterpillar_index"});
  const double through = number_at(run.summary, {"analysis", "head_overturn", "through_index"});
  if (!std::isfinite(c) || !std::isfinite(through)) return "unset title\n";
  return "C = " + number(c) + "; C_through = " + number(through) +
         "  # summary.json analysis.head_overturn.caterpillar_index, .through_index\n"
         "set title sprintf('caterpillar index C = %.2f, through the head C_through = %.2f "
         "(1 caterpillar, 0 mixing, -1 backward)', C, C_through)\n";
}

std::optional<GnuplotFigure> head_overturn_figure(const RunFolder& run, int height) {
  const std::optional<CsvTable> t = read_if_present(run.dir / "head_overturn.csv");
  if (!t || !any_value(*t, "forward_rotation", "head_count")) return std::nullopt;
  for (const char* c : {"time_s", "laid_down", "lifted", "through_down", "through_up"}) t->index(c);
  std::string b;
  b += "# Conclusion (5): how the head of the flow (its front-most particles, thrown grains left out)\n";
  b += "# overturns, from head_overturn.csv. Top: its angular momentum about its centroid, normalised and\n";
  b += "# signed so that +1 is a head rolling forward rigidly (a caterpillar's sense), -1 backward. Bottom:\n";
  b += "# grains laid down (top -> bed layer) and lifted (bed layer -> top) in the head since the start, and\n";
  b += "# the stays in the head that ended so (in at the top, out from the bed layer, and the reverse).\n";
  b += "data = " + quote("../head_overturn.csv") + "\n";
  b += "set multiplot layout 2,1\n";
  b += "set lmargin 10\n";
  b += "set title " + quote("Conclusion (5) - overturning of the head (" + run.scene + ")") + "\n";
  b += "set xlabel 'time t (s)'\n";
  b += "set ylabel 'forward rotation of the head'\n";
  b += "set yrange [-1:1]\n";
  b += "set xzeroaxis lt -1 lw 1\n";
  b += "plot data using 'time_s':(column('head_count') > 1 ? column('forward_rotation') : NaN) with lines lw 1 "
       "lc rgb '#0044aa' notitle\n";
  b += overturn_counts_title(run);
  b += "set ylabel 'grains in the head, since the start'\n";
  b += "set yrange [0:*]\n";
  b += top_left_key(4, height / 2);  // the lower of two panels
  b += "plot data using 'time_s':'laid_down' with lines lw 2 lc rgb '#0044aa' title 'laid down', \\\n"
       "     data using 'time_s':'lifted' with lines lw 2 lc rgb '#cc3311' title 'lifted', \\\n"
       "     data using 'time_s':'through_down' with lines dt 2 lw 2 lc rgb '#0044aa' "
       "title 'stays ended: in at the top, out from the bed layer', \\\n"
       "     data using 'time_s':'through_up' with lines dt 2 lw 2 lc rgb '#cc3311' "
       "title 'stays ended: in from the bed layer, out at the top'\n";
  b += "unset multiplot\n";
  return GnuplotFigure{"head_overturn", b};
}

}  // namespace

std::vector<PlotResult> plot_run(const std::string& run_dir, int width, int height) {
  check_plot_size(width, height);
  const RunFolder run = load_run_folder(run_dir);
  // Every input is read and checked before anything is drawn, so a broken run fails as a whole
  // instead of leaving half of its figures redrawn.
  std::vector<GnuplotFigure> figures;
  auto add = [&](std::optional<GnuplotFigure> f) {
    if (f) figures.push_back(std::move(*f));
  };
  add(mean_velocity_figure(run, height));
  add(velocity_profiles_figure(run, height));
  for (GnuplotFigure& f : wall_figures(run, height)) figures.push_back(std::move(f));
  add(passes_figure(run));
  add(head_radii_figure(run));
  add(head_overturn_figure(run, height));
  add(lesson_figure(run, height));
  if (figures.empty()) return {};
  return render_gnuplot_all(run.dir / "plots", figures, width, height);
}

}  // namespace debrisbox
