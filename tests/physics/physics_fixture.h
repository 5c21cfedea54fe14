// Builds a Simulation straight from scene JSON text, as the program does, for the verification tests.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "model/contact_law.h"

#include "model/scene_particles.h"
#include "model/wall_segments.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"

namespace debrisbox::testing {

inline std::unique_ptr<Simulation> make_simulation(const std::string& json) {
  const Scene scene = load_scene_text(json, "test.json");
  return debrisbox::make_simulation(scene, initial_state(scene));
}

// A head-on impact under the linear spring-dashpot with the no-tension clip, whose dashpot comes from a
// restitution e on a spring kn and an effective mass m_eff (tests/physics/restitution_test.cpp derives it): the
// force reaches zero before the overlap does, at omega_d t = phi, tan phi = -2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2),
// and the disks leave with e_clip = exp(-beta phi) (beta sin phi - cos phi), beta = zeta / sqrt(1 - zeta^2).
struct ClippedImpact {
  double restitution;  // |v_rel after| / |v_rel before|
  double duration;     // s, while the contact force is non-zero
};

inline ClippedImpact clipped_impact(double e, double kn, double m_eff) {
  const double zeta = damping_ratio_from_restitution(e);
  const double wd = std::sqrt(kn / m_eff) * std::sqrt(1.0 - zeta * zeta);
  const double beta = zeta / std::sqrt(1.0 - zeta * zeta);
  const double phi = M_PI - std::atan2(2.0 * zeta * std::sqrt(1.0 - zeta * zeta), 1.0 - 2.0 * zeta * zeta);
  return {std::exp(-beta * phi) * (beta * std::sin(phi) - std::cos(phi)), phi / wd};
}

}  // namespace debrisbox::testing
