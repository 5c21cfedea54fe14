#include "analysis/wall_load_estimate.h"

#include <cmath>

#include "analysis/observer.h"
#include "analysis/velocity_profile.h"

namespace debrisbox {

WallLoadEstimate::WallLoadEstimate(const Scene& scene, Vec2d wall_base, Vec2d wall_normal)
    : settings_(*scene.analysis), bed_(bed_polyline(scene)), rho_s_(scene.density), base_(wall_base), normal_(wall_normal) {
  if (scene.water) rho_w_ = scene.water->density;
}

void WallLoadEstimate::observe(const Simulation& sim) {
  if (!estimate_.is_null() && sim.time() > estimate_["impact_time"].get<double>() + 3.0) return;
  const Vec2d d = settings_.flow_direction;
  // The flow arriving at the wall: a section 15 m upstream of its base, 10 m each way along the flow.
  const double s_wall = base_.x * d.x + base_.y * d.y;
  const VelocityProfile p = velocity_profile(sim.state(), bed_, d, s_wall - 15.0, 10.0, settings_.profile_layers);
  const double c = p.solid_fraction;
  const double rho = rho_s_ * c + (rho_w_ ? *rho_w_ * (1.0 - c) : 0.0);
  const double v = p.mean_velocity;
  const double h = p.depth;
  // The normal of the wall against the flow direction: only that component of v loads it.
  const double vn = v * std::abs(normal_.x * d.x + normal_.y * d.y);
  const double force = settings_.wall_alpha * rho * vn * vn * h;
  // The first estimate is made at the first output time after the impact: its time stands for the impact's.
  const double impact = estimate_.is_null() ? sim.time() : estimate_["impact_time"].get<double>();
  if (!estimate_.is_null() && force <= estimate_["design_force_N_per_m"].get<double>()) return;
  estimate_ = {{"time", sim.time()},
               {"impact_time", impact},
               {"alpha", settings_.wall_alpha},
               {"upstream_velocity_m_per_s", v},
               {"upstream_depth_m", h},
               {"solid_fraction", c},
               {"bulk_density_kg_per_m3", rho},
               {"design_force_N_per_m", force},
               {"formula", "F = alpha rho v^2 h per unit width, rho = rho_s c + rho_w (1 - c)"}};
}

void WallLoadEstimate::save(BinaryWriter& out) const { save_json(out, estimate_); }

void WallLoadEstimate::restore(BinaryReader& in) { estimate_ = restore_json(in); }

}  // namespace debrisbox
