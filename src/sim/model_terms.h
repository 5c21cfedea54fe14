// The model a scene asks for, with every derived constant computed once at load:
// the law of each interaction class, the drag classes, global damping, gravity and the time step.
// Terms the scene does not name are absent here and cost nothing in the step.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/contact_law.h"
#include "scene/scene.h"

namespace debrisbox {

// An interaction class as the step uses it: its law, and how each of its contacts gets its dashpots.
struct InteractionLaw {
  ContactLaw law;
  bool from_restitution = false;
  double zeta = 0.0;                // damping ratio, when from_restitution
  double eta_n = 0.0, eta_s = 0.0;  // N·s/m, the dashpots of every contact otherwise
};

struct ModelTerms {
  InteractionLaw particle_particle;
  InteractionLaw particle_wall;
  std::optional<Water> water;
  std::optional<GlobalDamping> damping;
  Vec2d gravity;
  double dt = 0.0;

  static ModelTerms from_scene(const Scene& scene);

  // Drag coefficient CD of the radius class of r (water must be present).
  double drag_coefficient(double r) const;
  // CD a rho_w / 2 for a contact whose smaller disk has radius r (a = 2r): 0 when dry.
  double half_drag_factor(double r) const;
};

// The explicit-integration stability limit and the refusal rule (docs/design.md, "The time step").
struct StepLimit {
  double critical = 0.0;        // s, 2 sqrt(m_min / K_max) lowered for damping
  double safe_fraction = 0.0;   // dt must not exceed safe_fraction * critical
  double m_min = 0.0;           // kg
  double k_max = 0.0;           // N/m
  double zeta_max = 0.0;        // largest damping ratio of any class at m_min
  double allowed() const { return safe_fraction * critical; }
};

// Why 0.2: a disk in a dense 2D packing has up to 6 contacts, each with a normal and a tangential
// spring (Ks <= Kn); Gershgorin's bound puts its highest eigenfrequency at up to ~4 sqrt(K/m), i.e. the
// single-spring limit divided by ~4. 0.2 keeps that mode stable with margin for the dashpots.
inline constexpr double kSafeStepFraction = 0.2;

StepLimit step_limit(const ModelTerms& terms, double m_min);

}  // namespace debrisbox
