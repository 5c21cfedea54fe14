// series.csv: one row per output interval with the flow's bulk numbers.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "observers/observer.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

struct SeriesRow {
  double time = 0.0;              // s
  double kinetic_energy = 0.0;    // J per metre of depth
  double mean_speed = 0.0;        // m/s over mobile, alive particles
  double max_speed = 0.0;         // m/s
  double front = 0.0;             // m, max over mobile particles of x·front_direction
  std::int64_t contacts = 0;      // touching contacts (pairs and walls)
  double max_overlap_ratio = 0.0; // overlap / smaller radius
  std::int64_t alive = 0;         // particles still in the domain
  double elastic_energy = 0.0;    // J/m, the contact springs
  EnergyLedger ledger;            // the run's ledger so far (sim/energy_ledger.h)
  double energy_residual() const { return ledger.residual(kinetic_energy, elastic_energy); }
};

SeriesRow measure_series_row(const Simulation& sim, Vec2d front_direction);

class Series : public Observer {
 public:
  // `file` empty: rows are kept (the summary's final numbers, the stop condition) but no file is written.
  Series(std::filesystem::path file, std::string provenance, Vec2d front_direction);

  static std::string header();
  void add(const SeriesRow& row);
  // The CSV text: a provenance comment line, the header, then every row.
  std::string csv() const;
  bool empty() const { return lines_.empty(); }
  const SeriesRow& last() const { return last_; }

  std::string name() const override { return "series"; }
  void on_row(const Simulation& sim) override { add(measure_series_row(sim, front_direction_)); }
  void write_files(const Simulation& sim, Stage stage) override;
  void summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json& process) const override;
  void save(BinaryWriter& out) const override;
  void restore(BinaryReader& in) override;

 private:
  std::filesystem::path file_;
  std::string provenance_;
  Vec2d front_direction_;
  // Rows are kept as the text written, so that a resumed run reproduces the file byte for byte.
  std::vector<std::string> lines_;
  SeriesRow last_;
};

}  // namespace debrisbox
