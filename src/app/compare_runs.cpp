#include "app/compare_runs.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "app/run_scene.h"
#include "io/atomic_file.h"
#include "plots/plot_figures.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (columns[k] == name) return static_cast<int>(k);
    }
    return -1;
  }
};

// A debrisbox CSV: '#' provenance lines, a header, numeric rows.
Table read_csv(const fs::path& path) {
  Table t;
  std::istringstream in(read_file(path));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    std::vector<double> row;
    for (const std::string& c : cells) row.push_back(c.empty() ? NAN : std::strtod(c.c_str(), nullptr));
    t.rows.push_back(row);
  }
  return t;
}

// Value of `column` at the row whose time is nearest to t.
double at_time(const Table& t, const std::string& column, double time) {
  const int c = t.column(column);
  if (c < 0 || t.rows.empty()) return NAN;
  const std::vector<double>* best = &t.rows.front();
  for (const auto& r : t.rows) {
    if (std::abs(r[0] - time) < std::abs((*best)[0] - time)) best = &r;
  }
  return (*best)[static_cast<std::size_t>(c)];
}

double get(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->contains(k)) return NAN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : NAN;
}

}  // namespace

int compare_command(const std::string& run_a, const std::string& run_b, double every) {
  nlohmann::json sa, sb;
  Table ma, mb, sera, serb;
  try {
    sa = nlohmann::json::parse(read_file(fs::path(run_a) / "summary.json"));
    sb = nlohmann::json::parse(read_file(fs::path(run_b) / "summary.json"));
    ma = read_csv(fs::path(run_a) / "mean_velocity.csv");
    mb = read_csv(fs::path(run_b) / "mean_velocity.csv");
    sera = read_csv(fs::path(run_a) / "series.csv");
    serb = read_csv(fs::path(run_b) / "series.csv");
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << " (compare needs two finished runs of scenes with an analysis block)\n";
    return kExitBadInput;
  }
  const std::string na = sa["scene"]["name"], nb = sb["scene"]["name"];
  std::printf("%-34s %16s %16s\n", "", na.c_str(), nb.c_str());
  const auto line = [](const char* what, double a, double b, const char* f = "%16.3f") {
    std::printf("%-34s ", what);
    std::printf(f, a);
    std::printf(" ");
    std::printf(f, b);
    std::printf("\n");
  };
  std::printf("mean flow velocity (m/s), Fig. 12\n");
  const double t0 = std::max(ma.rows.front()[0], mb.rows.front()[0]);
  const double t1 = std::min(ma.rows.back()[0], mb.rows.back()[0]);
  std::string csv = "# debrisbox compare " + na + " " + nb + "\ntime_s,mean_flow_velocity_" + na + ",mean_flow_velocity_" +
                    nb + ",front_" + na + ",front_" + nb + "\n";
  for (double t = t0; t <= t1 + 1e-9; t += every) {
    char label[32];
    std::snprintf(label, sizeof label, "  t = %.2f s", t);
    const double va = at_time(ma, "mean_flow_velocity_m_per_s", t), vb = at_time(mb, "mean_flow_velocity_m_per_s", t);
    line(label, va, vb);
    char row[160];
    std::snprintf(row, sizeof row, "%.4f,%.6g,%.6g,%.6g,%.6g\n", t, va, vb, at_time(sera, "front_m", t),
                  at_time(serb, "front_m", t));
    csv += row;
  }
  line("front position at the end (m)", at_time(sera, "front_m", t1), at_time(serb, "front_m", t1));
  line("scattering: most isolated grains", get(sa, {"analysis", "scattering", "max_isolated"}),
       get(sb, {"analysis", "scattering", "max_isolated"}), "%16.0f");
  line("scattering: max height (m)", get(sa, {"analysis", "scattering", "max_height_above_bed_m"}),
       get(sb, {"analysis", "scattering", "max_height_above_bed_m"}));
  line("velocity deviation rms (m/s)", get(sa, {"analysis", "velocity_deviation_rms_mean_m_per_s"}),
       get(sb, {"analysis", "velocity_deviation_rms_mean_m_per_s"}));
  line("velocity roughness (relative)", get(sa, {"analysis", "velocity_roughness_mean"}),
       get(sb, {"analysis", "velocity_roughness_mean"}));
  std::printf("radius by rank from the head, least squares r = a + b rank (Fig. 31)\n");
  line("  initial slope b (mm/rank)", 1e3 * get(sa, {"analysis", "segregation", "initial", "slope_m_per_rank"}),
       1e3 * get(sb, {"analysis", "segregation", "initial", "slope_m_per_rank"}), "%16.4f");
  line("  final slope b (mm/rank)", 1e3 * get(sa, {"analysis", "segregation", "final", "slope_m_per_rank"}),
       1e3 * get(sb, {"analysis", "segregation", "final", "slope_m_per_rank"}), "%16.4f");
  line("  final intercept a (m)", get(sa, {"analysis", "segregation", "final", "intercept_m"}),
       get(sb, {"analysis", "segregation", "final", "intercept_m"}), "%16.4f");
  // The paper's conclusions (3) and (4), as these two runs show them (B is expected to be the wet one).
  bool slower = true;
  for (double t = std::max(t0, 4.0); t <= t1 + 1e-9; t += every) {
    slower = slower && at_time(mb, "mean_flow_velocity_m_per_s", t) < at_time(ma, "mean_flow_velocity_m_per_s", t);
  }
  const auto verdict = [](bool yes) { return yes ? "yes" : "no"; };
  std::printf("paper's conclusions, %s against %s:\n", nb.c_str(), na.c_str());
  std::printf("  (3) slower from 4 s on: %s; scatters less: %s\n", verdict(slower),
              verdict(get(sb, {"analysis", "scattering", "max_isolated"}) < get(sa, {"analysis", "scattering", "max_isolated"}) &&
                      get(sb, {"analysis", "scattering", "max_height_above_bed_m"}) <
                          get(sa, {"analysis", "scattering", "max_height_above_bed_m"})));
  std::printf("  (4) smoother velocity field (rms deviation from neighbours): %s\n",
              verdict(get(sb, {"analysis", "velocity_deviation_rms_mean_m_per_s"}) <
                      get(sa, {"analysis", "velocity_deviation_rms_mean_m_per_s"})));
  std::printf("  (1) boulders nearer the head (final slope < initial): %s %s, %s %s\n", na.c_str(),
              verdict(get(sa, {"analysis", "segregation", "final", "slope_m_per_rank"}) <
                      get(sa, {"analysis", "segregation", "initial", "slope_m_per_rank"})),
              nb.c_str(),
              verdict(get(sb, {"analysis", "segregation", "final", "slope_m_per_rank"}) <
                      get(sb, {"analysis", "segregation", "initial", "slope_m_per_rank"})));
  try {
    write_file_atomically(fs::path(run_b) / ("compare_" + na + ".csv"), csv);
    const auto plots = plot_comparison(run_a, run_b, run_b);
    if (!plots.empty()) std::printf("%zu comparison plots in %s/plots\n", plots.size(), run_b.c_str());
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace debrisbox
