// The hydrodynamic design estimate beside a wall probe (paper Fig. 17): F = alpha rho v^2 h per unit width,
// from the flow arriving at the wall (a section 15 m upstream of its base, 10 m each way along the flow).
// h, v and the solid fraction c are those of the section's dense core (analysis/dense_core.h): its bulk
// depth, its mean velocity (v's component along the wall's normal loads it) and its solid fraction, with
// rho = rho_s c + rho_w (1 - c). Before, h was the top of the highest particle: grains thrown out of the
// flow set it (16 m at c = 0.004 at the dam), and rho filled that height with water.
//
// Kept: the largest estimate over the first 3 s after the impact, i.e. the design load of the flow's
// densest, fastest arrival. The rule stands with the bulk measure: the head is too sparse to have a dense
// core (no estimate, F = 0, until the body arrives, ~1.8 s after the impact at the dam), and later the
// pile-up backing up from the wall into the section slows it, so its F falls; the 3 s bracket the body's
// passage, and the largest is what a wall must be designed for. What the wall then measured beside it
// (peak and mean normal force over F) is added by the probe's summary.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "io/binary_stream.h"
#include "model/bed_geometry.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

class WallLoadEstimate {
 public:
  // Needs the scene's analysis block (bed, flow direction, alpha, the dense-core threshold).
  WallLoadEstimate(const Scene& scene, Vec2d wall_base, Vec2d wall_normal);

  // At every output time once the wall has felt the flow.
  void observe(const Simulation& sim);
  // The kept estimate (null before the impact).
  const nlohmann::json& estimate() const { return estimate_; }
  // The estimate with the wall's measured peak and time-averaged normal force after the impact beside it,
  // as ratios to F (null when F is 0: no dense core reached the section).
  nlohmann::json with_measured(double peak_normal_force, double mean_normal_force_after_impact) const;

  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  AnalysisSettings settings_;
  Bed bed_;
  double rho_s_;
  std::optional<double> rho_w_;
  Vec2d base_, normal_;
  nlohmann::json estimate_;
};

}  // namespace debrisbox
