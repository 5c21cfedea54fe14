// The paper's analyses as one observer, driven by a scene's `analysis` block: mean velocity (Figs 12,
// 24), scattering and velocity-field roughness (conclusions 3 and 4), velocity profiles with Takahashi's
// fit (Figs 5, 6, 22, 23), per-particle velocity fields (Figs 7-11, 20, 21, 25), the deposit (Fig. 25),
// boulder concentration (Figs 26-31), and the head's overturning (conclusion 5). (The design estimate
// beside a wall probe, Fig. 17, is the wall probe's: observers/wall_load_estimate.h.) It reads the state
// at output times and writes CSVs; headline numbers go into summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/velocity_profile.h"
#include "io/table_writer.h"
#include "model/bed_geometry.h"
#include "observers/head_overturn_series.h"
#include "observers/observer.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

class FlowAnalyses : public Observer {
 public:
  // `reference` is the state the segregation analysis measures from (the assembly at its release).
  // Files go to `dir`, each headed by `provenance`.
  FlowAnalyses(const Scene& scene, ParticleState reference, std::filesystem::path dir, std::string provenance);

  std::string name() const override { return "analyses"; }
  void on_row(const Simulation& sim) override;
  // The time series at every stage; the segregation files (which compare the end with the release) at the end.
  void write_files(const Simulation& sim, Stage stage) override;
  void summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json& process) const override;
  void save(BinaryWriter& out) const override;
  void restore(BinaryReader& in) override;

 private:
  bool due(const std::vector<double>& times, std::size_t next, double t) const;
  // `head`: the row's head sample (null without a plain), the profile's section unless one is set.
  void record_profile(const Simulation& sim, const std::vector<int>* head);
  void record_field(const Simulation& sim);

  void write_segregation(const Simulation& sim) const;
  // The deposit's summary entry for the state `s` at `t` (analysis/deposit.h): the bulk and the mass at rest.
  nlohmann::json deposit_at(const ParticleState& s, double t, bool settled) const;

  // Settings, fixed for the run.
  AnalysisSettings settings_;
  Bed bed_;
  double dt_;
  double density_;
  std::filesystem::path dir_;
  std::string head_;  // the provenance line that heads every file
  // State: what save() and restore() carry.
  ParticleState reference_;
  std::uint64_t next_profile_ = 0, next_field_ = 0;
  TableText mean_csv_, metrics_csv_, profiles_csv_, fits_csv_;
  std::vector<std::pair<double, std::string>> fields_;  // time, CSV text
  nlohmann::json profiles_ = nlohmann::json::array();   // the fits' headline numbers, for the summary
  double roughness_sum_ = 0.0, deviation_sum_ = 0.0;
  std::int64_t roughness_rows_ = 0;
  std::int64_t max_isolated_ = 0;
  double max_height_ = 0.0;
  nlohmann::json deposit_;  // null until measured
  double last_mean_velocity_ = 0.0;
  HeadOverturnSeries overturn_;
};

}  // namespace debrisbox
