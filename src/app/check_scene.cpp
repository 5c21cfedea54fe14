#include "app/check_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "app/run_scene.h"
#include "app/scene_plan.h"
#include "model/wall_segments.h"
#include "scene/scene_error.h"

namespace debrisbox {

namespace {

// The development machine's measured throughput for a dense granular flow (README, benchmark), used
// only to turn the cost into a rough wall-time estimate.
constexpr double kNominalParticleStepsPerSecond = 5e6;

void print_class(const char* name, const InteractionClass& c, double m_small, double m_large, bool wall) {
  std::printf("  %-18s Kn %.4g N/m, Ks %.4g N/m, mu %.4g, ", name, c.kn, c.ks, c.mu);
  if (c.damping == InteractionClass::Damping::coefficients) {
    std::printf("eta_n %.4g N s/m, eta_s %.4g N s/m (given)\n", c.eta_n, c.eta_s);
    return;
  }
  const double l = std::log(c.restitution);
  const double zeta = -l / std::sqrt(M_PI * M_PI + l * l);
  // Effective masses: wall contacts use the disk's mass; pairs m1 m2 / (m1 + m2).
  const double lo = wall ? m_small : 0.5 * m_small;
  const double hi = wall ? m_large : 0.5 * m_large;
  std::printf("restitution %.4g -> damping ratio %.4g, eta_n %.4g .. %.4g N s/m per contact\n", c.restitution, zeta,
              2 * zeta * std::sqrt(lo * c.kn), 2 * zeta * std::sqrt(hi * c.kn));
}

}  // namespace

namespace {

// Sizes and masses of the mobile particles.
struct ParticleRanges {
  std::size_t fixed = 0;
  double r_lo = std::numeric_limits<double>::infinity(), r_hi = 0.0;
  double m_lo = std::numeric_limits<double>::infinity(), m_hi = 0.0, m_total = 0.0;
};

ParticleRanges particle_ranges(const ParticleState& p, double density) {
  ParticleRanges r;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) {
      ++r.fixed;
      continue;
    }
    const double m = density * M_PI * p.radius[i] * p.radius[i];
    r.r_lo = std::min(r.r_lo, p.radius[i]);
    r.r_hi = std::max(r.r_hi, p.radius[i]);
    r.m_lo = std::min(r.m_lo, m);
    r.m_hi = std::max(r.m_hi, m);
    r.m_total += m;
  }
  return r;
}

void print_chain(const ScenePlan& plan) {
  if (plan.chain.size() < 2) return;
  std::printf("starts from:");
  for (std::size_t k = plan.chain.size() - 1; k-- > 0;) {
    const StartFrom& st = *plan.chain[k + 1].start;
    if (st.at_end) std::printf(" %s at its end", plan.chain[k].file.c_str());
    else std::printf(" %s at %.4g s", plan.chain[k].file.c_str(), st.at);
    if (st.clock) std::printf(" (clock set to %.4g s)", *st.clock);
    std::printf("%s", k ? " <-" : "");
  }
  std::printf("\n");
}

// Water drag, global damping, wall probes, the stop condition, the analyses.
void print_terms(const Scene& s) {
  bool probes = false;
  for (const Wall& w : s.walls) probes = probes || w.record_forces;
  std::printf("model terms: water drag %s", s.water ? "on" : "off");
  if (s.water) {
    std::printf(" (rho_w %.4g kg/m^3, gap %.4g m, CD", s.water->density, s.water->gap);
    for (const DragClass& c : s.water->drag) {
      if (std::isinf(c.below_radius)) std::printf(" %.3g otherwise", c.cd);
      else std::printf(" %.3g below %.3g m,", c.cd, c.below_radius);
    }
    std::printf(")");
  }
  std::printf(", global damping %s", s.damping ? "on" : "off");
  if (s.damping) std::printf(" (Ci %.4g N s/m, Di %.4g N m s)", s.damping->translational, s.damping->rotational);
  std::printf(", wall probes %s", probes ? "on" : "off");
  if (s.stop) {
    std::printf(", stop when kinetic energy < %.4g J/m per particle after %.4g s", s.stop->kinetic_energy_per_particle,
                s.stop->after);
  }
  std::printf("\n");
  if (s.analysis) {
    std::printf("analysis: bed \"%s\", flow direction (%.4g, %.4g), %zu profile times, %zu field times%s\n",
                s.analysis->bed.c_str(), s.analysis->flow_direction.x, s.analysis->flow_direction.y,
                s.analysis->profile_times.size(), s.analysis->field_times.size(),
                s.analysis->plain_start ? ", head sample on the plain" : "");
  }
}

// The step against its limit, and what the run will cost.
void print_time_and_cost(const Scene& s, const StepLimit& lim, std::size_t particles) {
  std::printf("time step: dt %.4g s, critical %.4g s (2 sqrt(m_min/K_max), m_min %.4g kg, K_max %.4g N/m, damping ratio "
              "%.3g), ratio %.4f, allowed up to %.2f x critical\n",
              s.time.dt, lim.critical, lim.m_min, lim.k_max, lim.zeta_max, s.time.dt / lim.critical, lim.safe_fraction);
  const double t0 = s.start ? (s.start->clock ? *s.start->clock : s.start->at) : 0.0;
  const double steps = std::round((s.time.end - t0) / s.time.dt);
  const double cost = steps * static_cast<double>(particles);
  std::printf("run: t = %.4g .. %.4g s, %.0f steps, output every %.4g s\n", t0, s.time.end, steps,
              s.time.output_interval);
  std::printf("estimated cost: %.4g particle-steps (about %.0f s at %.0f M particle-steps/s)\n", cost,
              cost / kNominalParticleStepsPerSecond, kNominalParticleStepsPerSecond / 1e6);
}

}  // namespace

int check_command(const std::string& scene_file, const std::vector<Override>& overrides) {
  ScenePlan plan;
  try {
    plan = plan_scene(scene_file, overrides);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const Scene& s = plan.scene();
  const ParticleState& p = plan.root_state;
  const ParticleRanges r = particle_ranges(p, s.density);
  std::printf("scene %s (%s)\n", s.name.c_str(), s.file.c_str());
  if (!s.description.empty()) std::printf("  %s\n", s.description.c_str());
  print_chain(plan);
  std::printf("particles: %zu (%zu fixed), radius %.4g .. %.4g m, mass %.4g .. %.4g kg/m, total %.4g kg/m\n",
              p.size(), r.fixed, r.r_lo, r.r_hi, r.m_lo, r.m_hi, r.m_total);
  std::printf("walls: %zu polylines, %zu elements\n", s.walls.size(), build_wall_segments(s.walls).size());
  std::printf("interaction classes:\n");
  print_class("particle-particle", s.particle_particle, r.m_lo, r.m_hi, false);
  print_class("particle-wall", s.particle_wall, r.m_lo, r.m_hi, true);
  print_terms(s);
  print_time_and_cost(s, plan.limits.back(), p.size());
  return kExitDone;
}

}  // namespace debrisbox
