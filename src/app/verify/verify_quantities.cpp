#include "app/verify/verify_quantities.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/format.h"
#include "io/atomic_file.h"
#include "plots/figure_inputs.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSameTime = 1e-6;  // s: the tables write times with %.6f

// The number at `path` when the summary has that key (a null counts: the run has the quantity, without value).
void add_if_present(Quantities& q, const nlohmann::json& summary, std::initializer_list<const char*> path,
                    const std::string& name) {
  if (json_at(summary, path)) q.emplace_back(name, number_at(summary, path));
}

void add_flow_velocities(Quantities& q, const CsvTable& velocity) {
  const bool analysed = velocity.has("mean_flow_velocity_m_per_s");
  const std::string column = analysed ? "mean_flow_velocity_m_per_s" : "mean_speed_m_per_s";
  const std::string prefix = analysed ? "mean_flow_velocity_" : "mean_speed_";
  if (!velocity.has(column) || !velocity.has("time_s")) return;
  for (const double t : kFlowVelocityTimes) {
    const double v = value_at_time(velocity, column, t);
    if (std::isfinite(v)) q.emplace_back(prefix + format_double(t, "%g") + "s_m_per_s", v);
  }
}

void add_walls(Quantities& q, const nlohmann::json& summary) {
  const nlohmann::json* walls = json_at(summary, {"walls"});
  if (!walls || !walls->is_object()) return;
  for (auto it = walls->begin(); it != walls->end(); ++it) {
    const std::string& w = it.key();
    q.emplace_back(w + "_impact_time_s", number_at(it.value(), {"impact_time"}));
    q.emplace_back(w + "_peak_force_N_per_m", number_at(it.value(), {"peak_normal_force_N_per_m"}));
  }
}

std::optional<CsvTable> velocity_table(const fs::path& dir) {
  if (std::optional<CsvTable> t = read_if_present(dir / "mean_velocity.csv")) return t;
  return read_if_present(dir / "series.csv");
}

double largest_overlap(const fs::path& dir, const nlohmann::json& summary) {
  const std::optional<CsvTable> series = read_if_present(dir / "series.csv");
  if (!series || !series->has("max_overlap_ratio")) return number_at(summary, {"final", "max_overlap_ratio"});
  double m = kNaN;
  for (const double v : series->values("max_overlap_ratio")) {
    if (std::isfinite(v) && (std::isnan(m) || v > m)) m = v;
  }
  return m;
}

}  // namespace

double value_at_time(const CsvTable& table, const std::string& column, double t) {
  if (!table.has(column) || !table.has("time_s") || table.rows.empty()) return kNaN;
  const std::size_t time = table.index("time_s"), k = table.index(column);
  const std::vector<std::vector<double>>& rows = table.rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double>& b = rows[i];
    if (std::abs(b[time] - t) <= kSameTime) return b[k];
    if (i == 0 || !(b[time] > t)) continue;
    const std::vector<double>& a = rows[i - 1];
    if (!(a[time] < t)) return kNaN;
    const double w = (t - a[time]) / (b[time] - a[time]);
    return a[k] + w * (b[k] - a[k]);
  }
  // Past the last row: a run whose Δt does not divide its duration ends a fraction of a step early.
  if (rows.size() < 2) return kNaN;
  const double last = rows.back()[time], spacing = last - rows[rows.size() - 2][time];
  return t > last && t - last <= 0.5 * spacing ? rows.back()[k] : kNaN;
}

Quantities run_quantities(const nlohmann::json& summary, const CsvTable* velocity) {
  Quantities q;
  if (velocity) add_flow_velocities(q, *velocity);
  add_if_present(q, summary, {"final", "front"}, "front_m");
  add_if_present(q, summary, {"analysis", "scattering", "max_isolated"}, "scattering_isolated");
  add_if_present(q, summary, {"analysis", "scattering", "max_height_above_bed_m"}, "scattering_height_m");
  add_if_present(q, summary, {"analysis", "velocity_deviation_rms_mean_m_per_s"}, "velocity_deviation_m_per_s");
  add_walls(q, summary);
  add_if_present(q, summary, {"analysis", "deposit", "length_m"}, "deposit_length_m");
  add_if_present(q, summary, {"analysis", "deposit", "max_thickness_m"}, "deposit_thickness_m");
  add_if_present(q, summary, {"analysis", "segregation", "final", "slope_m_per_rank"}, "boulder_slope_m_per_rank");
  return q;
}

RunMeasures read_run_measures(const fs::path& run_dir) {
  const nlohmann::json summary = nlohmann::json::parse(read_file(run_dir / "summary.json"));
  const std::optional<CsvTable> velocity = velocity_table(run_dir);
  RunMeasures m;
  m.quantities = run_quantities(summary, velocity ? &*velocity : nullptr);
  m.cpu_s = number_at(summary, {"process", "cpu_time_s"});
  m.energy_residual = number_at(summary, {"energy", "residual_fraction"});
  m.max_overlap_ratio = largest_overlap(run_dir, summary);
  return m;
}

double quantity_value(const Quantities& q, const std::string& name) {
  const auto it = std::find_if(q.begin(), q.end(), [&](const auto& p) { return p.first == name; });
  return it == q.end() ? kNaN : it->second;
}

}  // namespace debrisbox
