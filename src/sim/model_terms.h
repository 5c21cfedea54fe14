// The model a scene asks for, with every derived constant computed once at load:
// the law of each interaction class and of each pair of materials, the drag classes, global damping, gravity
// and the time step.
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

// The law of the contacts between every two material rows (scene.h: MaterialRow) of a scene with
// contact.pairs, row-major over (1 + materials)^2 entries: a pair's law where it joins the two materials, the
// default class elsewhere (row 0, no material, included). A contact looks its law up from its two rows at
// every step, so that nothing about it is stored per contact (nor in checkpoints). Empty in a scene without
// pairs, whose step then looks nothing up.
struct MaterialLaws {
  std::size_t rows = 0;                           // 1 + the scene's materials; 0: no pairs
  std::vector<InteractionLaw> particle_particle;  // [a * rows + b]: disks of rows a and b (symmetric)
  std::vector<InteractionLaw> particle_wall;      // [a * rows + w]: a disk of row a, a wall element of row w
};

struct ModelTerms {
  InteractionLaw particle_particle;  // the default classes
  InteractionLaw particle_wall;
  std::vector<InteractionLaw> pairs;  // contact.pairs' laws, in the scene's order
  MaterialLaws materials;
  // Whether a law the particle-particle (particle-wall) contacts may use has rolling resistance: the force
  // loops compile it out when none has.
  bool particle_rolling = false;
  bool wall_rolling = false;
  std::optional<Water> water;
  std::optional<GlobalDamping> damping;
  Vec2d gravity;
  double dt = 0.0;
  VelocityScheme scheme = VelocityScheme::semi_implicit;  // where the velocity-dependent terms take the velocity

  static ModelTerms from_scene(const Scene& scene);

  bool has_pairs() const { return materials.rows > 0; }
  // The law of a contact between disks of rows a and b, and between a disk of row a and a wall element of row w.
  const InteractionLaw& pair_law(MaterialRow a, MaterialRow b) const {
    return has_pairs() ? materials.particle_particle[a * materials.rows + b] : particle_particle;
  }
  const InteractionLaw& wall_law(MaterialRow a, MaterialRow w) const {
    return has_pairs() ? materials.particle_wall[a * materials.rows + w] : particle_wall;
  }

  // Drag coefficient CD of the radius class of r (water must be present).
  double drag_coefficient(double r) const;
  // CD a rho_w / 2 for a contact whose smaller disk has radius r (a = 2r): 0 when dry.
  double half_drag_factor(double r) const;
};

// The explicit-integration stability limit and the refusal rule (docs/model.md, "The time step").
struct StepLimit {
  double critical = 0.0;        // s, 2 sqrt(m_min / K_max) lowered for damping
  double safe_fraction = 0.0;   // dt must not exceed safe_fraction * critical
  double m_min = 0.0;           // kg
  double k_max = 0.0;           // N/m
  double zeta_max = 0.0;        // largest damping ratio of any class or pair law at m_min
  double allowed() const { return safe_fraction * critical; }
};

// Why 0.2: a disk in a dense 2D packing has up to 6 contacts, each with a normal and a tangential
// spring (Ks <= Kn); Gershgorin's bound puts its highest eigenfrequency at up to ~4 sqrt(K/m), i.e. the
// single-spring limit divided by ~4. 0.2 keeps that mode stable with margin for the dashpots.
inline constexpr double kSafeStepFraction = 0.2;

// The critical step of the damped linear contact over its undamped 2 sqrt(m / k), for the damping ratio zeta
// (model_terms.cpp derives it and says why both schemes take it).
double damped_stability_factor(double zeta);

// Conservative with materials: the stiffest spring and the heaviest damping of any law (the default classes
// and every pair), each at the lightest mobile disk, whichever materials they join.
StepLimit step_limit(const ModelTerms& terms, double m_min);

}  // namespace debrisbox
