#include "app/report/compare_runs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/exit_status.h"
#include "common/format.h"
#include "io/atomic_file.h"
#include "io/csv_table.h"
#include "io/table_writer.h"
#include "plots/plot_figures.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// What compare reads of a finished run.
struct ComparedRun {
  std::string name;  // the scene's
  nlohmann::json summary;
  CsvTable mean_velocity, series;  // the time in their first column
};

// The times the velocity table runs over: both runs' common span, every `every` seconds.
struct TimeSpan {
  double t0 = 0, t1 = 0, every = 0;
};

CsvTable read_time_table(const fs::path& path) {
  CsvTable t = read_csv_table(path);
  if (t.rows.empty()) throw std::runtime_error(path.string() + " has no rows");
  return t;
}

// Reads both runs (summaries first, then each kind of table); false, having said why, when one is not a
// finished run. The scene names are not read here: a summary without one is a broken run, exit 1.
bool read_runs(const std::string& run_a, const std::string& run_b, ComparedRun& a, ComparedRun& b) {
  try {
    a.summary = nlohmann::json::parse(read_file(fs::path(run_a) / "summary.json"));
    b.summary = nlohmann::json::parse(read_file(fs::path(run_b) / "summary.json"));
    a.mean_velocity = read_time_table(fs::path(run_a) / "mean_velocity.csv");
    b.mean_velocity = read_time_table(fs::path(run_b) / "mean_velocity.csv");
    a.series = read_csv_table(fs::path(run_a) / "series.csv");
    b.series = read_csv_table(fs::path(run_b) / "series.csv");
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << " (compare needs two finished runs of scenes with an analysis block)\n";
    return false;
  }
  a.name = a.summary.at("scene").at("name").get<std::string>();
  b.name = b.summary.at("scene").at("name").get<std::string>();
  return true;
}

// Value of `column` at the row whose time is nearest to `time`; NaN without such a column or rows.
double at_time(const CsvTable& t, const std::string& column, double time) {
  if (!t.has(column) || t.rows.empty()) return NAN;
  const std::size_t c = t.index(column);
  const std::vector<double>* best = &t.rows.front();
  for (const auto& r : t.rows) {
    if (std::abs(r[0] - time) < std::abs((*best)[0] - time)) best = &r;
  }
  return (*best)[c];
}

double velocity_at(const ComparedRun& run, double time) {
  return at_time(run.mean_velocity, "mean_flow_velocity_m_per_s", time);
}

double front_at(const ComparedRun& run, double time) { return at_time(run.series, "front_m", time); }

// The summary's number at `path`, NaN when it has none.
double get(const ComparedRun& run, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &run.summary;
  for (const char* k : path) {
    if (!p->contains(k)) return NAN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : NAN;
}

// One row of the printed table: a label and both runs' values through the printf format `f`.
void print_pair(const std::string& what, double a, double b, const char* f = "%16.3f") {
  std::printf("%-34s %s %s\n", what.c_str(), format_double(a, f).c_str(), format_double(b, f).c_str());
}

TimeSpan common_span(const ComparedRun& a, const ComparedRun& b, double every) {
  return {std::max(a.mean_velocity.rows.front()[0], b.mean_velocity.rows.front()[0]),
          std::min(a.mean_velocity.rows.back()[0], b.mean_velocity.rows.back()[0]), every};
}

// Prints the mean velocities (Fig. 12) over the common span; returns them, with the fronts, as the
// compare CSV.
std::string velocity_table(const ComparedRun& a, const ComparedRun& b, const TimeSpan& span) {
  std::printf("mean flow velocity (m/s), Fig. 12\n");
  TableText csv(
      TableWriter({number_column("time_s", "s", "%.4f"), number_column("mean_flow_velocity_" + a.name, "m/s", "%.6g"),
                   number_column("mean_flow_velocity_" + b.name, "m/s", "%.6g"),
                   number_column("front_" + a.name, "m", "%.6g"), number_column("front_" + b.name, "m", "%.6g")}));
  for (double t = span.t0; t <= span.t1 + 1e-9; t += span.every) {
    const double va = velocity_at(a, t), vb = velocity_at(b, t);
    print_pair("  t = " + format_double(t, "%.2f") + " s", va, vb);
    csv.add({t, va, vb, front_at(a, t), front_at(b, t)});
  }
  return csv_comments({"debrisbox compare " + a.name + " " + b.name}) + csv.text();
}

void print_headline_numbers(const ComparedRun& a, const ComparedRun& b, const TimeSpan& span) {
  print_pair("front position at the end (m)", front_at(a, span.t1), front_at(b, span.t1));
  print_pair("scattering: most isolated grains", get(a, {"analysis", "scattering", "max_isolated"}),
             get(b, {"analysis", "scattering", "max_isolated"}), "%16.0f");
  print_pair("scattering: max height (m)", get(a, {"analysis", "scattering", "max_height_above_bed_m"}),
             get(b, {"analysis", "scattering", "max_height_above_bed_m"}));
  print_pair("velocity deviation rms (m/s)", get(a, {"analysis", "velocity_deviation_rms_mean_m_per_s"}),
             get(b, {"analysis", "velocity_deviation_rms_mean_m_per_s"}));
  print_pair("velocity roughness (relative)", get(a, {"analysis", "velocity_roughness_mean"}),
             get(b, {"analysis", "velocity_roughness_mean"}));
  std::printf("radius by rank from the head, least squares r = a + b rank (Fig. 31)\n");
  print_pair("  initial slope b (mm/rank)", 1e3 * get(a, {"analysis", "segregation", "initial", "slope_m_per_rank"}),
             1e3 * get(b, {"analysis", "segregation", "initial", "slope_m_per_rank"}), "%16.4f");
  print_pair("  final slope b (mm/rank)", 1e3 * get(a, {"analysis", "segregation", "final", "slope_m_per_rank"}),
             1e3 * get(b, {"analysis", "segregation", "final", "slope_m_per_rank"}), "%16.4f");
  print_pair("  final intercept a (m)", get(a, {"analysis", "segregation", "final", "intercept_m"}),
             get(b, {"analysis", "segregation", "final", "intercept_m"}), "%16.4f");
}

const char* verdict(bool yes) { return yes ? "yes" : "no"; }

// Final slope below the initial one: boulders moved nearer the head.
bool boulders_nearer_head(const ComparedRun& run) {
  return get(run, {"analysis", "segregation", "final", "slope_m_per_rank"}) <
         get(run, {"analysis", "segregation", "initial", "slope_m_per_rank"});
}

// The paper's conclusions (3), (4) and (1), as these two runs show them (B is expected to be the wet one).
void print_conclusions(const ComparedRun& a, const ComparedRun& b, const TimeSpan& span) {
  bool slower = true;
  for (double t = std::max(span.t0, 4.0); t <= span.t1 + 1e-9; t += span.every) {
    slower = slower && velocity_at(b, t) < velocity_at(a, t);
  }
  const bool scatters_less =
      get(b, {"analysis", "scattering", "max_isolated"}) < get(a, {"analysis", "scattering", "max_isolated"}) &&
      get(b, {"analysis", "scattering", "max_height_above_bed_m"}) <
          get(a, {"analysis", "scattering", "max_height_above_bed_m"});
  const bool smoother = get(b, {"analysis", "velocity_deviation_rms_mean_m_per_s"}) <
                        get(a, {"analysis", "velocity_deviation_rms_mean_m_per_s"});
  std::printf("paper's conclusions, %s against %s:\n", b.name.c_str(), a.name.c_str());
  std::printf("  (3) slower from 4 s on: %s; scatters less: %s\n", verdict(slower), verdict(scatters_less));
  std::printf("  (4) smoother velocity field (rms deviation from neighbours): %s\n", verdict(smoother));
  std::printf("  (1) boulders nearer the head (final slope < initial): %s %s, %s %s\n", a.name.c_str(),
              verdict(boulders_nearer_head(a)), b.name.c_str(), verdict(boulders_nearer_head(b)));
}

// compare_<scene A>.csv and the comparison plots, into run B's folder; the exit status.
int write_outputs(const std::string& run_a, const std::string& run_b, const std::string& name_a,
                  const std::string& csv) {
  try {
    write_file_atomically(fs::path(run_b) / ("compare_" + name_a + ".csv"), csv);
    const auto plots = plot_comparison(run_a, run_b, run_b);
    if (!plots.empty()) std::printf("%zu comparison plots in %s/plots\n", plots.size(), run_b.c_str());
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int compare_command(const std::string& run_a, const std::string& run_b, double every) {
  ComparedRun a, b;
  if (!read_runs(run_a, run_b, a, b)) return kExitBadInput;
  std::printf("%-34s %16s %16s\n", "", a.name.c_str(), b.name.c_str());
  const TimeSpan span = common_span(a, b, every);
  const std::string csv = velocity_table(a, b, span);
  print_headline_numbers(a, b, span);
  print_conclusions(a, b, span);
  return write_outputs(run_a, run_b, a.name, csv);
}

}  // namespace debrisbox
