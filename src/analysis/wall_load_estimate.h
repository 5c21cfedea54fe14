// The hydrodynamic design estimate beside a wall probe (paper Fig. 17): F = alpha rho v^2 h per unit width,
// from the flow arriving at the wall (a section 15 m upstream of its base), rho = rho_s c + rho_w (1 - c)
// with the measured solid fraction c. Kept: the largest estimate over the first 3 s after the impact, i.e.
// the design load of the flow's densest, fastest arrival (the head alone is too sparse to define a bulk
// density).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "analysis/bed_geometry.h"
#include "io/binary_stream.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

class WallLoadEstimate {
 public:
  // Needs the scene's analysis block (bed, flow direction, alpha).
  WallLoadEstimate(const Scene& scene, Vec2d wall_base, Vec2d wall_normal);

  // At every output time once the wall has felt the flow.
  void observe(const Simulation& sim);
  // The kept estimate (null before the impact).
  const nlohmann::json& estimate() const { return estimate_; }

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
