#include "sim/model_terms.h"

#include <algorithm>
#include <cmath>

namespace debrisbox {

namespace {

InteractionLaw make_law(const InteractionClass& c) {
  InteractionLaw l;
  l.law.kn = c.kn;
  l.law.ks = c.ks;
  l.law.mu = c.mu;
  l.law.mu_r = c.rolling_resistance;
  if (c.damping == InteractionClass::Damping::restitution) {
    l.from_restitution = true;
    l.zeta = damping_ratio_from_restitution(c.restitution);
  } else {
    l.eta_n = c.eta_n;
    l.eta_s = c.eta_s;
  }
  return l;
}

// Damping ratio of the normal dashpot of a class for a disk of mass m against a wall
// (the largest ratio the class produces: m_eff <= m).
double class_zeta(const InteractionLaw& l, double m) {
  if (l.from_restitution) return l.zeta;
  return l.eta_n / (2.0 * std::sqrt(m * l.law.kn));
}

// The two tables of a scene with pairs: the defaults everywhere, then each pair's law at (a, b) and (b, a).
MaterialLaws material_laws(const Scene& scene, const ModelTerms& t) {
  MaterialLaws m;
  if (scene.pairs.empty()) return m;
  m.rows = 1 + scene.materials.size();
  m.particle_particle.assign(m.rows * m.rows, t.particle_particle);
  m.particle_wall.assign(m.rows * m.rows, t.particle_wall);
  for (std::size_t k = 0; k < scene.pairs.size(); ++k) {
    const std::size_t a = scene.pairs[k].a, b = scene.pairs[k].b;
    for (std::vector<InteractionLaw>* table : {&m.particle_particle, &m.particle_wall}) {
      (*table)[a * m.rows + b] = t.pairs[k];
      (*table)[b * m.rows + a] = t.pairs[k];
    }
  }
  return m;
}

bool any_rolling(const InteractionLaw& fallback, const std::vector<InteractionLaw>& table) {
  if (table.empty()) return fallback.law.mu_r > 0.0;
  return std::any_of(table.begin(), table.end(), [](const InteractionLaw& l) { return l.law.mu_r > 0.0; });
}

}  // namespace

ModelTerms ModelTerms::from_scene(const Scene& scene) {
  ModelTerms t;
  t.particle_particle = make_law(scene.particle_particle);
  t.particle_wall = make_law(scene.particle_wall);
  for (const MaterialPair& p : scene.pairs) t.pairs.push_back(make_law(p.law));
  t.materials = material_laws(scene, t);
  t.particle_rolling = any_rolling(t.particle_particle, t.materials.particle_particle);
  t.wall_rolling = any_rolling(t.particle_wall, t.materials.particle_wall);
  t.water = scene.water;
  t.damping = scene.damping;
  t.gravity = scene.gravity;
  t.dt = scene.time.dt;
  t.scheme = scene.integration.scheme;
  return t;
}

double ModelTerms::drag_coefficient(double r) const {
  for (const DragClass& c : water->drag) {
    if (r < c.below_radius) return c.cd;
  }
  return water->drag.back().cd;
}

double ModelTerms::half_drag_factor(double r) const {
  if (!water) return 0.0;
  return 0.5 * drag_coefficient(r) * (2.0 * r) * water->density;
}

// Central differences on the damped oscillator x'' = -w^2 x - 2 zeta w v with the lagged velocity
// (v = (x_n - x_{n-1}) / dt) have the characteristic polynomial L^2 + (h^2 + 2 zeta h - 2) L + (1 - 2 zeta h),
// h = w dt, which loses stability where a root leaves the unit circle through -1: h^2 + 4 zeta h - 4 = 0, i.e.
// w dt = 2 (sqrt(1 + zeta^2) - zeta). The semi-implicit scheme takes a lone contact's own dashpot at the mean
// velocity over the step, stable up to the undamped w dt = 2 whatever zeta; but a disk with several contacts sees
// the others' dashpots as they were at the last step, and in a model of a column of disks on a floor (the paper's
// wall law, zeta 0.69) its limit stayed within a quarter of the lagged one, above it for short columns and
// converging to it for tall ones. So the refusal keeps the lagged limit for both schemes; the hard test
// (tests/hard/step_limit_test.cpp) settles a box at that limit, and sees it blow up beyond, under both.
double damped_stability_factor(double zeta) { return std::sqrt(1.0 + zeta * zeta) - zeta; }

StepLimit step_limit(const ModelTerms& terms, double m_min) {
  StepLimit s;
  s.m_min = m_min;
  s.k_max = std::max({terms.particle_particle.law.kn, terms.particle_particle.law.ks,
                      terms.particle_wall.law.kn, terms.particle_wall.law.ks});
  s.zeta_max = std::max(class_zeta(terms.particle_particle, m_min), class_zeta(terms.particle_wall, m_min));
  for (const InteractionLaw& p : terms.pairs) {
    s.k_max = std::max({s.k_max, p.law.kn, p.law.ks});
    s.zeta_max = std::max(s.zeta_max, class_zeta(p, m_min));
  }
  s.critical = 2.0 * std::sqrt(m_min / s.k_max) * damped_stability_factor(s.zeta_max);
  s.safe_fraction = kSafeStepFraction;
  return s;
}

}  // namespace debrisbox
