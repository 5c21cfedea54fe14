#include "observers/series.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/table_writer.h"

namespace debrisbox {

SeriesRow measure_series_row(const Simulation& sim, Vec2d dir) {
  SeriesRow row;
  const ParticleState& s = sim.state();
  row.time = sim.time();
  double speed_sum = 0.0;
  double front = -std::numeric_limits<double>::infinity();
  std::int64_t mobile = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i]) continue;
    ++row.alive;
    if (s.fixed[i]) continue;
    ++mobile;
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
    row.kinetic_energy += s.kinetic_energy(i);
    const double speed = std::sqrt(v2);
    speed_sum += speed;
    row.max_speed = std::max(row.max_speed, speed);
    front = std::max(front, s.x[i] * dir.x + s.y[i] * dir.y);
  }
  row.mean_speed = mobile ? speed_sum / static_cast<double>(mobile) : 0.0;
  row.front = mobile ? front : 0.0;
  const ContactMeasure c = sim.measure_contacts();
  row.contacts = c.touching;
  row.max_overlap_ratio = c.max_overlap_ratio;
  row.elastic_energy = c.elastic_energy;
  row.ledger = sim.ledger();
  return row;
}

Series::Series(std::filesystem::path file, std::string provenance, Vec2d front_direction)
    : file_(std::move(file)), provenance_(std::move(provenance)), front_direction_(front_direction) {}

namespace {

// series.csv's columns: the bulk numbers, then the energy ledger since the run's start (sim/energy_ledger.h).
const TableWriter& series_table() {
  static const TableWriter table({
      number_column("time_s", "s", "%.6f"),
      number_column("kinetic_energy_J_per_m", "J/m", "%.9g"),
      number_column("mean_speed_m_per_s", "m/s", "%.9g"),
      number_column("max_speed_m_per_s", "m/s", "%.9g"),
      number_column("front_m", "m", "%.9g"),
      integer_column("contacts"),
      number_column("max_overlap_ratio", "1", "%.6g"),
      integer_column("alive"),
      number_column("elastic_energy_J_per_m", "J/m", "%.9g"),
      number_column("gravity_work_J_per_m", "J/m", "%.9g"),
      number_column("normal_damping_J_per_m", "J/m", "%.9g"),
      number_column("tangential_damping_J_per_m", "J/m", "%.9g"),
      number_column("friction_J_per_m", "J/m", "%.9g"),
      number_column("drag_J_per_m", "J/m", "%.9g"),
      number_column("global_damping_J_per_m", "J/m", "%.9g"),
      number_column("rolling_resistance_J_per_m", "J/m", "%.9g"),
      number_column("removed_J_per_m", "J/m", "%.9g"),
      number_column("energy_residual_J_per_m", "J/m", "%.6g"),
  });
  return table;
}

}  // namespace

std::string Series::header() { return series_table().header(); }

void Series::add(const SeriesRow& r) {
  const EnergyLedger& l = r.ledger;
  lines_.push_back(
      series_table().row({r.time, r.kinetic_energy, r.mean_speed, r.max_speed, r.front, r.contacts, r.max_overlap_ratio,
                          r.alive, r.elastic_energy, l.gravity_work, l.normal_damping, l.tangential_damping, l.friction,
                          l.drag, l.global_damping, l.rolling_resistance, l.removed, r.energy_residual()}));
  last_ = r;
}

std::string Series::csv() const {
  std::string out = csv_comments({provenance_}) + header() + "\n";
  for (const std::string& l : lines_) out += l + "\n";
  return out;
}

void Series::write_files(const Simulation&, Stage) {
  if (!file_.empty()) write_file_atomically(file_, csv());
}

void Series::summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json&) const {
  summary["energy"] = energy_json(sim.ledger(), sim.measure_energy().kinetic, sim.measure_contacts().elastic_energy);
  if (lines_.empty()) return;
  const SeriesRow& r = last_;
  summary["final"] = {{"kinetic_energy", r.kinetic_energy}, {"mean_speed", r.mean_speed},
                      {"max_speed", r.max_speed},        {"front", r.front},
                      {"contacts", r.contacts},          {"max_overlap_ratio", r.max_overlap_ratio}};
}

void Series::save(BinaryWriter& out) const {
  out.u64(lines_.size());
  for (const std::string& l : lines_) out.str(l);
  for (double v : {last_.time, last_.kinetic_energy, last_.mean_speed, last_.max_speed, last_.front,
                   last_.max_overlap_ratio}) {
    out.f64(v);
  }
  out.u64(static_cast<std::uint64_t>(last_.contacts));
  out.u64(static_cast<std::uint64_t>(last_.alive));
  out.f64(last_.elastic_energy);
  last_.ledger.save(out);
}

void Series::restore(BinaryReader& in) {
  const std::uint64_t n = in.u64();
  if (n > in.remaining() / 8) throw std::runtime_error("series: corrupt row count");
  lines_.resize(static_cast<std::size_t>(n));
  for (std::string& l : lines_) l = in.str();
  for (double* v : {&last_.time, &last_.kinetic_energy, &last_.mean_speed, &last_.max_speed, &last_.front,
                    &last_.max_overlap_ratio}) {
    *v = in.f64();
  }
  last_.contacts = static_cast<std::int64_t>(in.u64());
  last_.alive = static_cast<std::int64_t>(in.u64());
  last_.elastic_energy = in.f64();
  last_.ledger.restore(in);
}

}  // namespace debrisbox
