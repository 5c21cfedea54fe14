#include "observers/wall_load_estimate.h"

#include <cmath>

#include "analysis/dense_core.h"
#include "observers/observer.h"

namespace debrisbox {

namespace {

// The section: centred 15 m upstream of the wall's base, 10 m each way along the flow.
constexpr double kUpstreamDistance = 15.0, kSectionHalfWidth = 10.0;
// The window after the impact over which the largest estimate is kept (see the header).
constexpr double kWindow = 3.0;

}  // namespace

WallLoadEstimate::WallLoadEstimate(const Scene& scene, Vec2d wall_base, Vec2d wall_normal)
    : settings_(*scene.analysis), bed_(bed_polyline(scene)), rho_s_(scene.density), base_(wall_base), normal_(wall_normal) {
  if (scene.water) rho_w_ = scene.water->density;
}

void WallLoadEstimate::observe(const Simulation& sim) {
  if (!estimate_.is_null() && sim.time() > estimate_["impact_time"].get<double>() + kWindow) return;
  const Vec2d d = settings_.flow_direction;
  const double s_wall = base_.x * d.x + base_.y * d.y;
  const DenseCore core = measure_dense_core(sim.state(), bed_, d, s_wall - kUpstreamDistance, kSectionHalfWidth,
                                            settings_.wall_dense_fraction);
  const double c = core.solid_fraction;
  const double rho = rho_s_ * c + (rho_w_ ? *rho_w_ * (1.0 - c) : 0.0);
  // The normal of the wall against the flow direction: only that component of v loads it.
  const double vn = core.velocity * std::abs(normal_.x * d.x + normal_.y * d.y);
  const double force = settings_.wall_alpha * rho * vn * vn * core.depth;
  // The first estimate is made at the first output time after the impact: its time stands for the impact's.
  const double impact = estimate_.is_null() ? sim.time() : estimate_["impact_time"].get<double>();
  if (!estimate_.is_null() && force <= estimate_["design_force_N_per_m"].get<double>()) return;
  estimate_ = {{"time", sim.time()},
               {"impact_time", impact},
               {"alpha", settings_.wall_alpha},
               {"upstream_velocity_m_per_s", core.velocity},
               {"velocity_normal_to_wall_m_per_s", vn},
               {"upstream_depth_m", core.depth},
               {"solid_fraction", c},
               {"bulk_density_kg_per_m3", rho},
               {"design_force_N_per_m", force},
               {"dense_fraction_threshold", settings_.wall_dense_fraction},
               {"slice_thickness_m", core.slice_thickness},
               {"core_count", core.count},
               {"section_count", core.section_count},
               {"formula", "F = alpha rho v^2 h per unit width, rho = rho_s c + rho_w (1 - c); h, v, c of the dense "
                           "core (solid fraction >= the threshold from the bed up) 15 m upstream"}};
}

nlohmann::json WallLoadEstimate::with_measured(double peak_normal_force, double mean_normal_force_after_impact) const {
  nlohmann::json out = estimate_;
  if (out.is_null()) return out;
  const double force = out["design_force_N_per_m"].get<double>();
  out["peak_to_design"] = force > 0.0 ? nlohmann::json(peak_normal_force / force) : nlohmann::json();
  out["mean_after_impact_to_design"] = force > 0.0 ? nlohmann::json(mean_normal_force_after_impact / force) : nlohmann::json();
  return out;
}

void WallLoadEstimate::save(BinaryWriter& out) const { save_json(out, estimate_); }

void WallLoadEstimate::restore(BinaryReader& in) { estimate_ = restore_json(in); }

}  // namespace debrisbox
