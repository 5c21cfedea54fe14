#include "plots/plot_figures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <future>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

#include "io/atomic_file.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------
// Inputs

// A debrisbox CSV: '#' provenance lines, a header, numeric rows (empty cells are NaN: head_radii
// leaves one column short when fewer particles are mobile at one of the two times).
struct Csv {
  fs::path path;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  bool has(const std::string& name) const {
    return std::find(columns.begin(), columns.end(), name) != columns.end();
  }
  std::size_t index(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) {
      std::string header;
      for (const std::string& c : columns) header += (header.empty() ? "" : ",") + c;
      throw std::runtime_error(path.string() + " has no column '" + name + "' (header: " + header + ")");
    }
    return static_cast<std::size_t>(it - columns.begin());
  }
  std::vector<double> values(const std::string& name) const {
    const std::size_t c = index(name);
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(c < r.size() ? r[c] : NAN);
    return out;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Parsed here as well as by gnuplot so that a malformed input is reported by file and line, and
// so the figure can be shaped by the data (which profile times, whether a curve has any points).
Csv read_csv(const fs::path& path) {
  Csv t;
  t.path = path;
  std::istringstream in(read_file(path));
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      continue;
    }
    std::vector<std::string> cells = split(line);
    if (t.columns.empty()) {
      t.columns = std::move(cells);
      continue;
    }
    if (cells.size() > t.columns.size()) {
      throw std::runtime_error(path.string() + " line " + std::to_string(number) + ": " +
                               std::to_string(cells.size()) + " cells under a header of " +
                               std::to_string(t.columns.size()));
    }
    std::vector<double> row;
    for (const std::string& c : cells) {
      if (c.empty()) {
        row.push_back(NAN);
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (end == c.c_str() || *end != '\0') {
        throw std::runtime_error(path.string() + " line " + std::to_string(number) + ": '" + c +
                                 "' is not a number");
      }
      row.push_back(v);
    }
    row.resize(t.columns.size(), NAN);
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty()) throw std::runtime_error(path.string() + " has no header line");
  return t;
}

// Present means "the run wrote it": a path that exists but cannot be read (a folder, no
// permission) is an error, not a figure silently left out.
std::optional<Csv> read_if_present(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  return read_csv(path);
}

// The scene name in a provenance line "debrisbox 0.1.0, scene NAME (file, hash ...)".
std::string scene_from_provenance(const std::string& provenance) {
  const std::string key = ", scene ";
  const std::size_t at = provenance.find(key);
  if (at == std::string::npos) return {};
  const std::size_t begin = at + key.size();
  const std::size_t end = provenance.find_first_of(" (,", begin);
  return provenance.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

const nlohmann::json* find(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return p;
}

double number_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = find(j, path);
  return p && p->is_number() ? p->get<double>() : NAN;
}

struct Run {
  fs::path dir;
  std::string scene;
  nlohmann::json summary;  // null when the run has no summary.json
  bool deposition = false;
};

Run load_run(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw std::runtime_error("cannot plot " + dir.string() + ": not a run folder (no such directory)");
  }
  Run run;
  run.dir = dir;
  const fs::path summary = dir / "summary.json";
  if (fs::exists(summary, ec)) {
    try {
      run.summary = nlohmann::json::parse(read_file(summary));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(summary.string() + " is not valid JSON: " + e.what());
    }
    if (const nlohmann::json* n = find(run.summary, {"scene", "name"}); n && n->is_string()) {
      run.scene = n->get<std::string>();
    }
  }
  // Without a summary (a run cut short), the provenance line every CSV starts with names it.
  for (const char* f : {"mean_velocity.csv", "series.csv", "flow_metrics.csv", "head_radii.csv"}) {
    if (!run.scene.empty()) break;
    if (!fs::exists(dir / f, ec)) continue;
    std::istringstream in(read_file(dir / f));
    std::string line;
    std::getline(in, line);
    run.scene = scene_from_provenance(line);
  }
  if (run.scene.empty()) run.scene = fs::absolute(dir).lexically_normal().filename().string();
  if (run.scene.empty()) run.scene = "run";
  // The deposition's runs sample the head (Fig. 24) and measure the deposit; slope runs do neither.
  run.deposition = find(run.summary, {"analysis", "deposit"}) != nullptr;
  return run;
}

// ---------------------------------------------------------------------------------------------
// Script text

// A gnuplot single-quoted string: only the quote itself needs escaping, by doubling it.
std::string q(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Enough digits that the plotted constants are the run's values, not rounded ones.
std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The data file as the script in `plots_dir` must name it: relative, so that a run folder can be
// moved or shared with its plots and the scripts still run.
std::string data_path(const fs::path& plots_dir, const fs::path& file) {
  std::error_code ec;
  const fs::path from = fs::weakly_canonical(fs::absolute(plots_dir), ec);
  const fs::path to = fs::weakly_canonical(fs::absolute(file), ec);
  fs::path rel = to.lexically_relative(from);
  return (rel.empty() ? to : rel).generic_string();
}

std::string preamble(const std::string& name, const std::string& output, int width, int height) {
  std::string s;
  s += "# " + name + ".gp: written by debrisbox " + std::string(kVersion) +
       ". Restyle and redraw with: cd plots && gnuplot " + name + ".gp\n";
  // noenhanced: scene and column names have underscores, which enhanced text would subscript.
  s += "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
       " noenhanced font 'Sans,11'\n";
  s += "set output " + q(output) + "\n";
  s += "set encoding utf8\n";
  s += "set datafile separator ','\n";
  s += "set datafile commentschars '#'  # the provenance line; the header names the columns below\n";
  s += "set grid\n";
  return s;
}

struct Figure {
  std::string name;
  std::string body;
};

// A boxed key in the top left corner, with the y range stretched upwards by the key's height so
// that it covers no data: an opaque key over the curves hid the top of the deepest profile. The
// key's height is estimated from the row count at the 11 pt font (about 17 px a row) and the plot
// area (the image less about 90 px of title and axis labels).
std::string top_left_key(int rows, int height) {
  const double plot_px = std::max(100.0, height - 90.0);
  const double fraction = std::min(0.6, (17.0 * rows + 12.0) / plot_px);
  char buf[160];
  std::snprintf(buf, sizeof buf, "set key top left Left reverse box opaque\nset offsets 0, 0, graph %.3f, 0\n",
                fraction / (1.0 - fraction));
  return buf;
}

// True when some row has a finite value in `column` (and, when given, `count` > 0): a plot element
// with no valid points makes gnuplot warn, and a figure made only of such elements fails.
bool any_value(const Csv& t, const std::string& column, const std::string& count = {}) {
  const std::vector<double> v = t.values(column);
  const std::vector<double> n = count.empty() ? std::vector<double>(v.size(), 1.0) : t.values(count);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i]) && n[i] > 0) return true;
  }
  return false;
}

struct Line {
  double intercept = NAN;
  double slope = NAN;
  bool ok() const { return std::isfinite(intercept) && std::isfinite(slope); }
};

// The regression line of radius on rank, as segregation.cpp fits it, for runs without a summary.
Line least_squares(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    sx += x[i];
    sy += y[i];
    n += 1;
  }
  if (n == 0) return {};
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  const double slope = sxx > 0 ? sxy / sxx : 0.0;
  return {my - slope * mx, slope};
}

// The summary's line when it has one (exact radii), else the fit of the CSV's rounded radii.
Line head_line(const Run& run, const Csv& radii, const char* which, const std::string& column) {
  Line l{number_at(run.summary, {"analysis", "segregation", which, "intercept_m"}),
         number_at(run.summary, {"analysis", "segregation", which, "slope_m_per_rank"})};
  if (l.ok()) return l;
  return least_squares(radii.values("rank"), radii.values(column));
}

double max_rank(const Csv& radii) {
  double n = 0;
  for (double r : radii.values("rank")) {
    if (std::isfinite(r)) n = std::max(n, r);
  }
  return n;
}

// ---------------------------------------------------------------------------------------------
// Figures of one run

std::optional<Figure> mean_velocity_figure(const Run& run, int height) {
  const std::optional<Csv> t = read_if_present(run.dir / "mean_velocity.csv");
  if (!t || !any_value(*t, "mean_flow_velocity_m_per_s")) return std::nullopt;
  t->index("time_s");
  const bool head = t->has("head_sample_mean_velocity_m_per_s") &&
                    any_value(*t, "head_sample_mean_velocity_m_per_s", "head_sample_count");
  const std::string fig = run.deposition ? "Fig. 24" : "Fig. 12";
  std::string b;
  b += "# " + fig + ": mean flow velocity" + (head ? " and head-sample mean velocity" : "") +
       " vs time, from mean_velocity.csv\n";
  b += "data = " + q("../mean_velocity.csv") + "\n";
  b += "set title " + q(fig + " - mean flow velocity" + (head ? " and head-sample mean velocity" : "") +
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
  return Figure{"mean_velocity", b};
}

struct ProfileFit {
  double surface_velocity = NAN;  // u_s, m/s
  double depth = NAN;             // h, m
};

std::optional<Figure> velocity_profiles_figure(const Run& run, int height) {
  const std::optional<Csv> t = read_if_present(run.dir / "velocity_profiles.csv");
  if (!t) return std::nullopt;
  const std::vector<double> time = t->values("time_s");
  const std::vector<double> u = t->values("u_mean_m_per_s");
  const std::vector<double> count = t->values("count");
  t->index("z_mid_m");

  // Profile times in file order, keeping only those with an occupied layer.
  std::vector<double> times;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]) || !(count[i] > 0) || !std::isfinite(u[i])) continue;
    if (std::none_of(times.begin(), times.end(), [&](double s) { return std::abs(s - time[i]) < 1e-6; })) {
      times.push_back(time[i]);
    }
  }
  if (times.empty()) return std::nullopt;

  std::vector<std::pair<double, ProfileFit>> fits;
  if (const std::optional<Csv> f = read_if_present(run.dir / "profile_fits.csv")) {
    const std::vector<double> ft = f->values("time_s");
    const std::vector<double> us = f->values("surface_velocity_m_per_s");
    const std::vector<double> h = f->values("depth_m");
    for (std::size_t i = 0; i < ft.size(); ++i) fits.push_back({ft[i], {us[i], h[i]}});
  } else if (const nlohmann::json* p = find(run.summary, {"analysis", "profiles"}); p && p->is_array()) {
    for (const nlohmann::json& e : *p) {
      fits.push_back({number_at(e, {"time"}),
                      {number_at(e, {"surface_velocity_m_per_s"}), number_at(e, {"depth_m"})}});
    }
  }
  auto fit_at = [&](double when) -> std::optional<ProfileFit> {
    for (const auto& [ft, fit] : fits) {
      if (std::abs(ft - when) < 1e-6 && std::isfinite(fit.surface_velocity) && fit.depth > 0) return fit;
    }
    return std::nullopt;
  };

  const std::string fig = run.deposition ? "Figs 22, 23" : "Figs 5, 6";
  std::string b;
  b += "# " + fig + ": flow velocity vs height above the bed at each profile time (points, from\n";
  b += "# velocity_profiles.csv, occupied layers only) and the fitted Takahashi profile (lines)\n";
  b += "#   u(z) = u_s (1 - (1 - z/h)^1.5), u_s and h per time from profile_fits.csv.\n";
  b += "data = " + q("../velocity_profiles.csv") + "\n";
  b += "takahashi(z, us, h) = us * (1 - (1 - z/h)**1.5)\n";
  bool any_fit = false;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string i = std::to_string(k + 1);
    b += "t" + i + " = " + num(times[k]);
    if (const std::optional<ProfileFit> fit = fit_at(times[k])) {
      b += "; us" + i + " = " + num(fit->surface_velocity) + "; h" + i + " = " + num(fit->depth) +
           "  # s, m/s, m";
      any_fit = true;
    } else {
      b += "  # s (no Takahashi fit at this time)";
    }
    b += "\n";
  }
  b += "set title " + q(fig + " - velocity vs height above the bed with Takahashi fits (" + run.scene + ")") +
       "\n";
  b += "set xlabel 'flow velocity u (m/s)'\n";
  b += "set ylabel 'height above the bed z (m)'\n";
  b += "set yrange [0:*]\n";
  b += "set samples 200\n";
  b += top_left_key(static_cast<int>(times.size()) + (any_fit ? 1 : 0), height);
  b += "plot ";
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string i = std::to_string(k + 1);
    const std::string lt = " lt " + i;
    const bool fitted = fit_at(times[k]).has_value();
    if (k > 0) b += ", \\\n     ";
    b += "data using (abs(column('time_s') - t" + i +
         ") < 1e-6 && column('count') > 0 ? column('u_mean_m_per_s') : NaN):'z_mid_m' with points" + lt +
         " pt 7 ps 1.1 title ";
    b += fitted ? "sprintf('t = %g s  (u_s = %.1f m/s, h = %.2f m)', t" + i + ", us" + i + ", h" + i + ")"
                : "sprintf('t = %g s', t" + i + ")";
    if (fitted) {
      b += ", \\\n     [z=0:h" + i + "] '+' using (takahashi(z, us" + i + ", h" + i + ")):(z) with lines" + lt +
           " lw 2 notitle";
    }
  }
  if (any_fit) b += ", \\\n     keyentry with lines lc 'black' lw 2 title 'lines: Takahashi fit'";
  b += "\n";
  return Figure{"velocity_profiles", b};
}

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
    std::istringstream in(read_file(p));
    std::string line, header;
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] != '#') {
        header = line;
        break;
      }
    }
    const std::vector<std::string> cols = split(header);
    auto has = [&](const char* c) { return std::find(cols.begin(), cols.end(), c) != cols.end(); };
    if (has("normal_force_mean_N_per_m")) {
      walls[stem].totals = p;
    } else if (has("max_runup_m") && stem.size() > 6 && stem.ends_with("_runup")) {
      walls[stem.substr(0, stem.size() - 6)].runup = p;
    }
  }
  return walls;
}

std::vector<Figure> wall_figures(const Run& run, int height) {
  std::vector<Figure> out;
  for (const auto& [wall, files] : wall_files(run.dir)) {
    if (!files.totals.empty()) {
      const Csv t = read_csv(files.totals);
      for (const char* c : {"time_s", "moment_mean_Nm_per_m", "moment_peak_Nm_per_m"}) t.index(c);
      if (any_value(t, "normal_force_mean_N_per_m") || any_value(t, "normal_force_peak_N_per_m")) {
        const std::string data = "data = " + q("../" + files.totals.filename().string()) + "\n";
        const double design = number_at(
            run.summary, {"analysis", "wall_design_estimates", wall.c_str(), "design_force_N_per_m"});
        std::string b;
        b += "# Fig. 17: total normal force on wall " + wall + " per unit width, mean and peak over each\n";
        b += "# output interval, from " + files.totals.filename().string() + "; forces shown in MN/m.\n";
        b += data;
        if (std::isfinite(design)) {
          b += "F_design = " + num(design / 1e6) +
               "  # MN/m: summary.json analysis.wall_design_estimates." + wall +
               ".design_force_N_per_m / 1e6\n";
        }
        b += "set title " + q("Fig. 17 - total normal force on wall " + wall + " vs time (" + run.scene + ")") +
             "\n";
        b += "set xlabel 'time t (s)'\n";
        b += "set ylabel 'total normal force per unit width (MN/m)'\n";
        // Below: inside, the key would sit on the design line, which runs along the top.
        b += "set key below Left reverse\n";
        if (std::isfinite(design)) {
          b += "set label 1 sprintf('design estimate F = %.2f MN/m', F_design) at graph 0.98, first F_design "
               "right offset 0,0.8 front\n";
        }
        b += "plot data using 'time_s':(column('normal_force_peak_N_per_m') / 1e6) with lines lw 1 "
             "lc rgb '#ee7733' title 'peak per interval', \\\n"
             "     data using 'time_s':(column('normal_force_mean_N_per_m') / 1e6) with lines lw 2 "
             "lc rgb '#0044aa' title 'mean per interval'";
        if (std::isfinite(design)) {
          b += ", \\\n     F_design with lines dt 2 lw 2 lc 'black' "
               "title 'design estimate F = alpha rho v^2 h'";
        }
        b += "\n";
        out.push_back({"wall_force_" + wall, b});

        std::string m;
        m += "# Fig. 18: base moment of wall " + wall + " per unit width, mean and peak over each output\n";
        m += "# interval, from " + files.totals.filename().string() + "; moments shown in MN m/m.\n";
        m += data;
        m += "set title " + q("Fig. 18 - base moment on wall " + wall + " vs time (" + run.scene + ")") + "\n";
        m += "set xlabel 'time t (s)'\n";
        m += "set ylabel 'base moment per unit width (MN·m/m)'\n";
        m += top_left_key(2, height);
        m += "plot data using 'time_s':(column('moment_peak_Nm_per_m') / 1e6) with lines lw 1 "
             "lc rgb '#ee7733' title 'peak per interval', \\\n"
             "     data using 'time_s':(column('moment_mean_Nm_per_m') / 1e6) with lines lw 2 "
             "lc rgb '#0044aa' title 'mean per interval'\n";
        out.push_back({"wall_moment_" + wall, m});
      }
    }
    if (!files.runup.empty()) {
      const Csv r = read_csv(files.runup);
      r.index("time_s");
      if (any_value(r, "max_runup_m")) {
        std::string b;
        b += "# Highest particle in contact with wall " + wall + ", measured along the wall, from\n";
        b += "# " + files.runup.filename().string() + ".\n";
        b += "data = " + q("../" + files.runup.filename().string()) + "\n";
        b += "set title " + q("run-up along wall " + wall + " vs time (" + run.scene + ")") + "\n";
        b += "set xlabel 'time t (s)'\n";
        b += "set ylabel 'max run-up height along the wall (m)'\n";
        b += "set yrange [0:*]\n";
        b += top_left_key(1, height);
        b += "plot data using 'time_s':'max_runup_m' with lines lw 2 lc rgb '#0044aa' title 'max run-up'\n";
        out.push_back({"wall_runup_" + wall, b});
      }
    }
  }
  return out;
}

std::optional<Figure> passes_figure(const Run& run) {
  const std::optional<Csv> t = read_if_present(run.dir / "passes_by_radius.csv");
  if (!t || !any_value(*t, "mean_passes")) return std::nullopt;
  t->index("radius_lo_m");
  t->index("radius_hi_m");
  std::string b;
  b += "# Fig. 26: mean passes per class of initial radius, from passes_by_radius.csv. A particle's\n";
  b += "# passes = particles it overtook - particles that overtook it; positive moved to the head.\n";
  b += "# Labels: particles in the class.\n";
  b += "data = " + q("../passes_by_radius.csv") + "\n";
  b += "mid(dummy) = (column('radius_lo_m') + column('radius_hi_m')) / 2  # m, class centre\n";
  b += "set title " + q("Fig. 26 - mean passes per radius class (" + run.scene + ")") + "\n";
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
  return Figure{"passes", b};
}

std::string line_title(const char* what, const Line& l) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: r = %.4f m %+.2e m x rank", what, l.intercept, l.slope);
  return buf;
}

std::optional<Figure> head_radii_figure(const Run& run) {
  const std::optional<Csv> t = read_if_present(run.dir / "head_radii.csv");
  if (!t) return std::nullopt;
  const bool initial = any_value(*t, "radius_initial_m");
  const bool final = any_value(*t, "radius_final_m");
  if (!initial && !final) return std::nullopt;
  const Line li = initial ? head_line(run, *t, "initial", "radius_initial_m") : Line{};
  const Line lf = final ? head_line(run, *t, "final", "radius_final_m") : Line{};
  std::string b;
  b += "# Figs 27-30: radius of the particles nearest the head vs their rank (1 = front), initially and\n";
  b += "# finally, from head_radii.csv, with least-squares lines radius = a + b rank (a, b from summary.json\n";
  b += "# analysis.segregation, else fitted to the CSV). b < 0: boulders concentrate in the head.\n";
  b += "data = " + q("../head_radii.csv") + "\n";
  b += "n_head = " + num(max_rank(*t)) + "\n";
  if (li.ok()) b += "a_initial = " + num(li.intercept) + "; b_initial = " + num(li.slope) + "  # m, m per rank\n";
  if (lf.ok()) b += "a_final = " + num(lf.intercept) + "; b_final = " + num(lf.slope) + "  # m, m per rank\n";
  b += "set title " + q("Figs 27-30 - particle radius vs rank from the head (" + run.scene + ")") + "\n";
  b += "set xlabel 'rank from the head (1 = front)'\n";
  b += "set ylabel 'particle radius (m)'\n";
  b += "set xrange [0:n_head + 1]\n";
  b += "set key below Left reverse  # no box: gnuplot 5.4 draws a boxed key below over the x label\n";
  std::vector<std::string> parts;
  if (initial) {
    parts.push_back("data using 'rank':'radius_initial_m' with points pt 6 ps 0.9 lc rgb '#777777' "
                    "title 'initial'");
  }
  if (final) {
    parts.push_back("data using 'rank':'radius_final_m' with points pt 7 ps 0.9 lc rgb '#cc3311' "
                    "title 'final'");
  }
  if (li.ok()) {
    parts.push_back("a_initial + b_initial * x with lines dt 2 lw 2 lc rgb '#333333' title " +
                    q(line_title("initial fit", li)));
  }
  if (lf.ok()) {
    parts.push_back("a_final + b_final * x with lines lw 2 lc rgb '#cc3311' title " + q(line_title("final fit", lf)));
  }
  b += "plot ";
  for (std::size_t k = 0; k < parts.size(); ++k) b += (k ? ", \\\n     " : "") + parts[k];
  b += "\n";
  return Figure{"head_radii", b};
}

// ---------------------------------------------------------------------------------------------
// Drawing

void check_size(int width, int height) {
  if (width < 16 || width > 20000 || height < 16 || height > 20000) {
    throw std::invalid_argument("plot size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 16..20000 pixels");
  }
}

// Removes the named files on every exit path of render_gnuplot.
class TempFiles {
 public:
  void add(fs::path p) { paths_.push_back(std::move(p)); }
  ~TempFiles() {
    std::error_code ec;
    for (const fs::path& p : paths_) fs::remove(p, ec);
  }

 private:
  std::vector<fs::path> paths_;
};

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
}

// One gnuplot process per figure, as many at once as there are cores (each mostly waits for its own
// start-up: 80 ms of a 4-figure run's 320 ms, one at a time). The first failure, in figure order, is thrown
// once all have finished.
std::vector<PlotResult> render_all(const fs::path& plots_dir, const std::vector<Figure>& figures, int width,
                                   int height) {
  const std::size_t batch = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::future<PlotResult>> pending;
  std::vector<PlotResult> out;
  std::exception_ptr first_error;
  for (std::size_t start = 0; start < figures.size(); start += batch) {
    pending.clear();
    for (std::size_t i = start; i < std::min(figures.size(), start + batch); ++i) {
      pending.push_back(std::async(std::launch::async, [&, i] {
        return render_gnuplot(plots_dir.string(), figures[i].name, figures[i].body, width, height);
      }));
    }
    for (auto& p : pending) {
      try {
        out.push_back(p.get());
      } catch (...) {
        if (!first_error) first_error = std::current_exception();
      }
    }
  }
  if (first_error) std::rethrow_exception(first_error);
  return out;
}

}  // namespace

PlotResult render_gnuplot(const std::string& plots_dir, const std::string& name, const std::string& body,
                          int width, int height) {
  check_size(width, height);
  if (name.empty() || name.find('/') != std::string::npos || name[0] == '.') {
    throw std::invalid_argument("plot name '" + name + "' must be a plain file name");
  }
  const fs::path dir(plots_dir);
  const fs::path script = dir / (name + ".gp");
  const fs::path png = dir / (name + ".png");
  const std::string pid = std::to_string(::getpid());
  const std::string temp_png = "." + name + ".png.tmp." + pid;
  // Every temporary name is `.NAME.tmp.PID`, as everywhere in debrisbox, so that what a killed run leaves
  // is recognised and cleared by the next run into the folder (app/output_folder.h).
  const std::string temp_script = "." + name + ".gp.run.tmp." + pid;
  const std::string log = "." + name + ".log.tmp." + pid;

  // The user's script outputs <name>.png; gnuplot runs a copy that differs only in its output line
  // (so gnuplot's line numbers match the user's script) and draws into a temp file, because gnuplot
  // creates the output when the script starts and would leave an empty or partial PNG on failure.
  write_file_atomically(script, preamble(name, name + ".png", width, height) + body);
  TempFiles temps;
  temps.add(dir / temp_png);
  temps.add(dir / temp_script);
  temps.add(dir / log);
  write_file_atomically(dir / temp_script, preamble(name, temp_png, width, height) + body);

  const std::string command = "cd " + shell_quote(dir.string()) + " && gnuplot " + shell_quote(temp_script) +
                              " > " + shell_quote(log) + " 2>&1";
  const int status = std::system(command.c_str());
  std::string messages;
  {
    std::error_code ec;
    if (fs::exists(dir / log, ec)) messages = read_file(dir / log);
  }
  replace_all(messages, temp_script, name + ".gp");
  const std::size_t first = messages.find_first_not_of("\n ");
  messages = first == std::string::npos ? std::string() : messages.substr(first);
  while (!messages.empty() && (messages.back() == '\n' || messages.back() == ' ')) messages.pop_back();
  if (messages.size() > 2000) messages = "..." + messages.substr(messages.size() - 2000);

  const int code = status == -1 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (code != 0) {
    std::string what = "gnuplot failed on " + script.string() + " (exit status " + std::to_string(code) + ")";
    if (!messages.empty()) what += ":\n" + messages;
    if (code == 127) what += "\n(is gnuplot installed and on PATH?)";
    throw std::runtime_error(what);
  }
  std::error_code ec;
  if (!fs::exists(dir / temp_png, ec) || fs::file_size(dir / temp_png, ec) == 0) {
    throw std::runtime_error("gnuplot drew nothing from " + script.string() +
                             (messages.empty() ? std::string() : ":\n" + messages));
  }
  fs::rename(dir / temp_png, png, ec);
  if (ec) throw std::runtime_error("cannot move the plot into place as " + png.string() + ": " + ec.message());
  return PlotResult{name, png.string(), script.string()};
}

std::vector<PlotResult> plot_run(const std::string& run_dir, int width, int height) {
  check_size(width, height);
  const Run run = load_run(run_dir);
  // Every input is read and checked before anything is drawn, so a broken run fails as a whole
  // instead of leaving half of its figures redrawn.
  std::vector<Figure> figures;
  auto add = [&](std::optional<Figure> f) {
    if (f) figures.push_back(std::move(*f));
  };
  add(mean_velocity_figure(run, height));
  add(velocity_profiles_figure(run, height));
  for (Figure& f : wall_figures(run, height)) figures.push_back(std::move(f));
  add(passes_figure(run));
  add(head_radii_figure(run));
  if (figures.empty()) return {};
  return render_all(run.dir / "plots", figures, width, height);
}

std::vector<PlotResult> plot_comparison(const std::string& run_a, const std::string& run_b,
                                        const std::string& out_dir, int width, int height) {
  check_size(width, height);
  const Run a = load_run(run_a);
  const Run b = load_run(run_b);
  const fs::path plots_dir = fs::path(out_dir) / "plots";
  // Both scenes may share a name (the same scene run twice); the folder then tells them apart.
  std::string name_a = a.scene, name_b = b.scene;
  if (name_a == name_b) {
    name_a += " (" + a.dir.filename().string() + ")";
    name_b += " (" + b.dir.filename().string() + ")";
  }
  const std::string versus = name_a + " vs " + name_b;
  auto paths = [&](const char* file) {
    return "data_a = " + q(data_path(plots_dir, a.dir / file)) + "\ndata_b = " + q(data_path(plots_dir, b.dir / file)) +
           "\n";
  };

  std::vector<Figure> figures;
  {
    const std::optional<Csv> ma = read_if_present(a.dir / "mean_velocity.csv");
    const std::optional<Csv> mb = read_if_present(b.dir / "mean_velocity.csv");
    if (ma && mb && any_value(*ma, "mean_flow_velocity_m_per_s") && any_value(*mb, "mean_flow_velocity_m_per_s")) {
      ma->index("time_s");
      mb->index("time_s");
      std::string s;
      s += "# Fig. 12: mean flow velocity vs time of two runs, from their mean_velocity.csv.\n";
      s += paths("mean_velocity.csv");
      s += "set title " + q("Fig. 12 - mean flow velocity vs time: " + versus) + "\n";
      s += "set xlabel 'time t (s)'\n";
      s += "set ylabel 'mean flow velocity (m/s)'\n";
      s += top_left_key(2, height);
      s += "plot data_a using 'time_s':'mean_flow_velocity_m_per_s' with lines lw 2 lc rgb '#0044aa' title " +
           q(name_a) + ", \\\n     data_b using 'time_s':'mean_flow_velocity_m_per_s' with lines lw 2 dt 1 "
           "lc rgb '#cc3311' title " + q(name_b) + "\n";
      figures.push_back({"comparison_mean_velocity", s});
    }
  }
  {
    const std::optional<Csv> ra = read_if_present(a.dir / "head_radii.csv");
    const std::optional<Csv> rb = read_if_present(b.dir / "head_radii.csv");
    if (ra && rb) {
      const Line ia = head_line(a, *ra, "initial", "radius_initial_m");
      const Line ib = head_line(b, *rb, "initial", "radius_initial_m");
      const Line fa = head_line(a, *ra, "final", "radius_final_m");
      const Line fb = head_line(b, *rb, "final", "radius_final_m");
      if (ia.ok() && fa.ok() && fb.ok()) {
        // Runs on the paper's slope start from one state; a second initial line only when they differ.
        const bool same_start = ib.ok() && std::abs(ib.intercept - ia.intercept) <= 1e-9 * std::abs(ia.intercept) &&
                                std::abs(ib.slope - ia.slope) <= 1e-9 * std::abs(ia.slope) + 1e-15;
        std::string s;
        s += "# Fig. 31: least-squares lines radius = a + b rank of the particles nearest the head, initially\n";
        s += "# and at the end of both runs (from summary.json analysis.segregation, else fitted to\n";
        s += "# head_radii.csv). data_a and data_b are not drawn; to show the radii as well add e.g.\n";
        s += "#   data_b using 'rank':'radius_final_m' with points pt 7 lc rgb '#cc3311' notitle\n";
        s += paths("head_radii.csv");
        s += "n_head = " + num(std::max(max_rank(*ra), max_rank(*rb))) + "\n";
        s += "a_initial = " + num(ia.intercept) + "; b_initial = " + num(ia.slope) + "  # m, m per rank, " +
             name_a + "\n";
        if (!same_start && ib.ok()) {
          s += "a_initial_b = " + num(ib.intercept) + "; b_initial_b = " + num(ib.slope) + "  # m, m per rank, " +
               name_b + "\n";
        }
        s += "a_final_a = " + num(fa.intercept) + "; b_final_a = " + num(fa.slope) + "  # m, m per rank, " +
             name_a + "\n";
        s += "a_final_b = " + num(fb.intercept) + "; b_final_b = " + num(fb.slope) + "  # m, m per rank, " +
             name_b + "\n";
        s += "set title " + q("Fig. 31 - radius vs rank from the head, regression lines: " + versus) + "\n";
        s += "set xlabel 'rank from the head (1 = front)'\n";
        s += "set ylabel 'particle radius (m)'\n";
        s += "set xrange [0:n_head + 1]\n";
        s += "set key below Left reverse\n";
        s += "plot a_initial + b_initial * x with lines dt 2 lw 2 lc rgb '#333333' title " +
             q(line_title(same_start ? "initial (both runs)" : ("initial, " + name_a).c_str(), ia));
        if (!same_start && ib.ok()) {
          s += ", \\\n     a_initial_b + b_initial_b * x with lines dt 3 lw 2 lc rgb '#777777' title " +
               q(line_title(("initial, " + name_b).c_str(), ib));
        }
        s += ", \\\n     a_final_a + b_final_a * x with lines lw 2 lc rgb '#0044aa' title " +
             q(line_title(("final, " + name_a).c_str(), fa));
        s += ", \\\n     a_final_b + b_final_b * x with lines lw 2 lc rgb '#cc3311' title " +
             q(line_title(("final, " + name_b).c_str(), fb));
        s += "\n";
        figures.push_back({"comparison_head_radii", s});
      }
    }
  }
  {
    const std::optional<Csv> sa = read_if_present(a.dir / "flow_metrics.csv");
    const std::optional<Csv> sb = read_if_present(b.dir / "flow_metrics.csv");
    if (sa && sb && any_value(*sa, "isolated") && any_value(*sb, "isolated")) {
      sa->index("time_s");
      sb->index("time_s");
      std::string s;
      s += "# Scattering: isolated particles (farther than their own diameter from every other particle and\n";
      s += "# from the bed) vs time, from flow_metrics.csv.\n";
      s += paths("flow_metrics.csv");
      s += "set title " + q("scattering - isolated particles vs time: " + versus) + "\n";
      s += "set xlabel 'time t (s)'\n";
      s += "set ylabel 'isolated particles (count)'\n";
      s += "set yrange [0:*]\n";
      s += top_left_key(2, height);
      s += "plot data_a using 'time_s':'isolated' with lines lw 2 lc rgb '#0044aa' title " + q(name_a) +
           ", \\\n     data_b using 'time_s':'isolated' with lines lw 2 lc rgb '#cc3311' title " + q(name_b) + "\n";
      figures.push_back({"comparison_scattering", s});
    }
  }
  if (figures.empty()) return {};
  return render_all(plots_dir, figures, width, height);
}

}  // namespace debrisbox
