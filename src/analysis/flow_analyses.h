// The paper's analyses as one observer, driven by a scene's `analysis` block: mean velocity (Figs 12,
// 24), scattering and velocity-field roughness (conclusions 3 and 4), velocity profiles with Takahashi's
// fit (Figs 5, 6, 22, 23), per-particle velocity fields (Figs 7-11, 20, 21, 25), the deposit (Fig. 25),
// boulder concentration (Figs 26-31) and the hydrodynamic design estimate beside a wall probe (Fig. 17).
// It reads the state at output times and writes CSVs; headline numbers go into summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/bed_geometry.h"
#include "analysis/velocity_profile.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

class FlowAnalyses {
 public:
  // `reference` is the state the segregation analysis measures from (the assembly at its release).
  FlowAnalyses(const Scene& scene, ParticleState reference);

  // At every output time.
  void row(const Simulation& sim);
  // Once a wall probe has felt the flow: the design estimate from the flow just upstream of it.
  void estimate_wall_load(const Simulation& sim, const std::string& wall, Vec2d base, Vec2d normal);
  void write(const Simulation& sim, const std::string& dir, const std::string& provenance,
             nlohmann::json& summary) const;

 private:
  bool due(const std::vector<double>& times, std::size_t next, double t) const;
  // `head`: the row's head sample (null without a plain), the profile's section unless one is set.
  void record_profile(const Simulation& sim, const std::vector<int>* head);
  void record_field(const Simulation& sim);

  AnalysisSettings settings_;
  Bed bed_;
  double dt_;
  double rho_s_;
  std::optional<double> rho_w_;
  ParticleState reference_;
  std::size_t next_profile_ = 0, next_field_ = 0;
  std::string mean_csv_, metrics_csv_, profiles_csv_, fits_csv_;
  std::vector<std::pair<double, std::string>> fields_;  // time, CSV text
  std::vector<VelocityProfile> profiles_;
  double roughness_sum_ = 0.0, deviation_sum_ = 0.0;
  int roughness_rows_ = 0;
  int max_isolated_ = 0;
  double max_height_ = 0.0;
  std::optional<nlohmann::json> deposit_;
  nlohmann::json wall_estimates_ = nlohmann::json::object();
  double last_mean_velocity_ = 0.0;
};

}  // namespace debrisbox
