// Wall probes (paper Figs 15-18): the force on every element of a wall that records forces, its total
// normal force and its bending moment about the wall's base.
//
// Contact forces on a wall are a train of short pulses, so sampling them at output times would alias.
// The probe accumulates every step: each output row holds the mean over the interval (impulse / time) and
// the largest per-step value within it.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/table_writer.h"
#include "observers/observer.h"
#include "observers/wall_load_estimate.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

struct WallProbeSummary {
  std::string wall;
  double impact_time = -1.0;      // s, first step with a force on the wall (-1: never touched)
  double peak_normal_force = 0.0; // N/m, largest per-step total normal force
  double peak_time = 0.0;         // s
  double peak_moment = 0.0;       // N·m/m, largest per-step |moment| about the base
  double mean_normal_force_after_impact = 0.0;  // N/m, time average from the impact to the end
  double mean_moment_after_impact = 0.0;        // N·m/m
  // Run-up (paper §4, conclusion 6): particles within a band of the wall's upstream face.
  double max_runup = 0.0;          // m, highest particle top along the wall above its base
  double max_runup_time = 0.0;     // s
  double max_rising_speed = 0.0;   // m/s, largest mean along-wall velocity (up) of the band
  double max_falling_speed = 0.0;  // m/s, largest mean along-wall velocity down the wall after the peak
  bool ran_up_and_fell_back = false;  // rose above a third of the wall and then fell back down it
};

class WallProbe : public Observer {
 public:
  // `wall` indexes scene.walls; `push_direction` orients the wall's normal (the flow pushes along it).
  // Files go to `dir` (wall_<name>.csv, wall_<name>_elements.csv, wall_<name>_runup.csv). With the scene's
  // analysis block, the probe also keeps the hydrodynamic design estimate (wall_load_estimate.h).
  WallProbe(const Scene& scene, const Simulation& sim, std::size_t wall, Vec2d push_direction,
            std::filesystem::path dir, std::string provenance);

  void accumulate(const Simulation& sim);  // every step
  void row(double time);                   // at each output time: closes the interval
  void observe_runup(const ParticleState& state, double time);  // at each output time
  WallProbeSummary summary() const;
  const std::string& wall_name() const { return name_; }
  Vec2d normal() const { return normal_; }
  Vec2d base() const { return base_; }

  std::string name() const override { return "wall:" + name_; }
  bool every_step() const override { return true; }
  void on_step(const Simulation& sim) override { accumulate(sim); }
  void on_row(const Simulation& sim) override;
  void write_files(const Simulation& sim, Stage stage) override;
  void summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json& process) const override;
  void save(BinaryWriter& out) const override;
  void restore(BinaryReader& in) override;

 private:
  std::filesystem::path dir_;
  std::string head_;
  std::string name_;
  std::vector<std::size_t> segments_;  // simulation segment indices of this wall
  std::vector<double> mid_x_, mid_y_;
  Vec2d normal_, base_;
  double height_ = 0.0;  // m, extent of the wall along its own direction
  double moment_sign_ = 1.0;
  // Current interval.
  std::vector<double> sum_fx_, sum_fy_;
  double sum_normal_ = 0.0, sum_moment_ = 0.0, max_normal_ = 0.0, max_moment_ = 0.0;
  std::int64_t steps_ = 0;
  // Whole run.
  std::int64_t steps_after_impact_ = 0;
  double total_normal_after_ = 0.0, total_moment_after_ = 0.0;
  WallProbeSummary summary_;
  TableText totals_csv_, elements_csv_, runup_csv_;
  std::unique_ptr<WallLoadEstimate> estimate_;  // with the analysis block only
};

}  // namespace debrisbox
