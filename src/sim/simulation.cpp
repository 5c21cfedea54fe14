#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace debrisbox {

Simulation::Simulation(ModelTerms terms, std::vector<WallSegment> segments, ParticleState state, double time_origin,
                       std::int64_t steps)
    : terms_(std::move(terms)),
      segments_(std::move(segments)),
      state_(std::move(state)),
      detector_(segments_, terms_.water ? terms_.water->gap : 0.0,
                pair_initialiser(), wall_initialiser()),
      time_origin_(time_origin),
      steps_(steps) {
  reach_ = terms_.water ? terms_.water->gap : 0.0;
  any_record_ = std::any_of(segments_.begin(), segments_.end(), [](const WallSegment& s) { return s.records; });
  choose_force_loops();
  seg_fx_.assign(segments_.size(), 0.0);
  seg_fy_.assign(segments_.size(), 0.0);
  seg_moment_.assign(segments_.size(), 0.0);
  seg_base_x_.resize(segments_.size());
  seg_base_y_.resize(segments_.size());
  for (std::size_t k = 0; k < segments_.size(); ++k) {  // each wall's first point, in one pass
    const bool same_wall = k > 0 && segments_[k - 1].wall == segments_[k].wall;
    seg_base_x_[k] = same_wall ? seg_base_x_[k - 1] : segments_[k].ax;
    seg_base_y_[k] = same_wall ? seg_base_y_[k - 1] : segments_[k].ay;
  }
  fx_.assign(state_.size(), 0.0);
  fy_.assign(state_.size(), 0.0);
  torque_.assign(state_.size(), 0.0);
  if (semi_implicit()) {  // no step before: the first one takes the lagged scheme's velocities (starting_)
    step_vx_ = state_.vx;
    step_vy_ = state_.vy;
    step_omega_ = state_.omega;
  }
  // A state built array by array (tests, tools) may leave out the materials: its disks then have none. Any other
  // length is a caller's mistake, which the look-ups of the step would turn into reads out of bounds.
  if (state_.material.empty()) state_.material.assign(state_.size(), 0);
  if (state_.material.size() != state_.size()) {
    throw std::invalid_argument("Simulation: " + std::to_string(state_.material.size()) + " particle materials for " +
                                std::to_string(state_.size()) + " particles");
  }
  detector_.insert_particles(state_);
}

namespace {

// The coefficients a contact gets when it begins, fixed for its lifetime: dashpots from a restitution need
// the effective mass of the pair; drag uses the smaller disk's radius and CD (docs/model.md).
ContactState begun_contact(const InteractionLaw& l, double m_eff, double half_drag) {
  ContactState c;
  if (l.from_restitution) {
    c.eta_n = dashpot_for_damping_ratio(l.zeta, m_eff, l.law.kn);
    c.eta_s = dashpot_for_damping_ratio(l.zeta, m_eff, l.law.ks);
  } else {
    c.eta_n = l.eta_n;
    c.eta_s = l.eta_s;
  }
  c.drag = half_drag;
  return c;
}

}  // namespace

// The law of a contact that begins is found from its disks' (and wall's) materials only in a scene with pairs;
// without, it is the class's, with no look-up: a term a scene does not use costs nothing.
template <bool kPairs>
void Simulation::init_pair(PairSlot& p) const {
  const auto i = static_cast<std::size_t>(p.i), j = static_cast<std::size_t>(p.j);
  const double mi = state_.mass[i], mj = state_.mass[j];
  // A fixed disk acts as infinitely heavy: m_eff is then the mobile disk's mass.
  const double m_eff = state_.fixed[i] ? mj : state_.fixed[j] ? mi : mi * mj / (mi + mj);
  const InteractionLaw& law = kPairs ? terms_.pair_law(state_.material[i], state_.material[j]) : terms_.particle_particle;
  p.contact = begun_contact(law, m_eff, terms_.half_drag_factor(std::min(state_.radius[i], state_.radius[j])));
}

template <bool kPairs>
void Simulation::init_wall(WallSlot& w) const {
  const auto i = static_cast<std::size_t>(w.i);
  const InteractionLaw& law =
      kPairs ? terms_.wall_law(state_.material[i], segments_[static_cast<std::size_t>(w.seg)].material) : terms_.particle_wall;
  w.contact = begun_contact(law, state_.mass[i], terms_.half_drag_factor(state_.radius[i]));
}

ContactDetector::PairInit Simulation::pair_initialiser() {
  if (terms_.has_pairs()) return [this](PairSlot& p) { init_pair<true>(p); };
  return [this](PairSlot& p) { init_pair<false>(p); };
}

ContactDetector::WallInit Simulation::wall_initialiser() {
  if (terms_.has_pairs()) return [this](WallSlot& w) { init_wall<true>(w); };
  return [this](WallSlot& w) { init_wall<false>(w); };
}

namespace {

// The pair's inverse effective masses along n and t, which bound the drag (water_drag_limited).
struct InverseMass {
  double n = 0.0, t = 0.0;
};

// What the contacts of one force loop dissipated in this step (energy_ledger.h says how each is counted), kept
// as the few multiply-adds a contact can afford. It is the contact law's sink. The two terms every touching
// contact adds to are local (registers); friction and the drag, which the loop's registers cannot all hold
// without spilling the hot ones, go straight to the ledger's memory (`friction`, J/m, and `drag_power`, W/m).
struct Dissipation {
  double normal = 0.0, tangential = 0.0;  // W/m: the dashpots' powers
  double* friction = nullptr;             // J/m
  double* drag_power = nullptr;           // W/m
  double* rolling = nullptr;              // J/m
  double half_ks = 0.0;                   // ks / 2 of the contact's law: its class's, or with pairs set per contact
  double dt = 0.0;
  double inv_dt = 0.0;

  // The clip: the spring energy the no-tension clip drops (the spring force at vn did no work), and the
  // tangential history it ends.
  void clipped(double spring_force, double vn, double shear_before) {
    normal += spring_force * vn;
    *friction += half_ks * shear_before * shear_before;
  }
  void pushed(double eta_n, double vn) { normal += eta_n * vn * vn; }
  void stuck(double eta_s, double vs) { tangential += eta_s * vs * vs; }
  // -fs vs dt, less what the spring gained: ks/2 (after^2 - before^2).
  void slipped(double before, double after, double fs, double vs) {
    *friction += half_ks * (before * before - after * after) - fs * vs * dt;
  }
  // Rolling resistance's torque on i (j had its opposite) against w_rel = w_i - w_j: -torque w_rel dt >= 0.
  void rolled(double torque, double w_rel) { *rolling -= torque * w_rel * dt; }
  // Under the semi-implicit scheme, what the tangential force took over the last step's interval, exactly as the
  // kicks applied it: the leapfrog's kick at each step gives the kinetic energy F v_mid dt, which summed over the
  // steps is, interval by interval, the mean of the forces at its two ends times the displacement over it,
  // (fs_last + fs_now) / 2 vs_moved dt; less what the spring gained from `before` (the shear at the last step) to
  // `after`. Exact for any branch the law took at either end (stick, slip, clip, the contact's end), so that the
  // dashpot and the slip, at velocities estimated within the step, are booked at what they did. To friction where
  // the contact slipped at either end, to the tangential dashpot otherwise.
  void tangential_interval(double before, double after, double fs_last, double fs_now, double vs_moved,
                           bool slipped) {
    const double lost = half_ks * (before * before - after * after) - 0.5 * (fs_last + fs_now) * vs_moved * dt;
    if (slipped) {
      *friction += lost;
    } else {
      tangential += lost * inv_dt;
    }
  }
};

// What the semi-implicit scheme's law tells its ledger while it runs: the normal terms as they are taken; the
// tangential ones are booked after it, over the step's interval (Dissipation::tangential_interval).
struct NormalSink {
  Dissipation& d;
  void clipped(double spring_force, double vn, double /*shear_before*/) { d.normal += spring_force * vn; }
  void pushed(double eta_n, double vn) { d.pushed(eta_n, vn); }
  void stuck(double /*eta_s*/, double /*vs*/) {}
  void slipped(double /*before*/, double /*after*/, double /*fs*/, double /*vs*/) {}
};

// Whether a contact's law force of the last step, fs_last with fn_last, was the Coulomb cap (the law sets it to
// mu fn exactly when it slips).
inline bool slipped_last(const ContactLaw& law, double fn_last, double fs_last) {
  return fs_last != 0.0 && std::abs(fs_last) >= law.mu * fn_last;
}

// A contact's history ends (separated, or out of reach). Its tangential spring is not booked: once apart it
// holds at most (mu fn)^2 / (2 ks) of the last touching step's fn (the Coulomb cap cut it back as fn fell),
// an O(dt^2) leftover of the discrete separation that belongs in the residual, and leaving it there spares
// every candidate that does not touch (most of them) a test.
inline void end_history(ContactState& c) {
  c.shear = 0.0;
  c.fn = c.fs = 0.0;
}

// What a slot puts on its partner j: the normal and tangential force (drag included), and the contact
// law's own normal force, which alone sets the rolling resistance.
struct SlotForce {
  double fn = 0.0, fs = 0.0;
  double contact_fn = 0.0;
};

// The relative velocity of a slot's contact point along n and t: the one the step starts from (half a step on at
// the last step's accelerations under the semi-implicit scheme, what the drag across a film takes; the moved one
// under the lagged scheme), and the one the last step moved it with (what advances the tangential spring and
// bounds the drag).
struct SlotVelocity {
  double vn = 0.0, vs = 0.0;
  double vn_moved = 0.0, vs_moved = 0.0;
};

// A contact out of touch since the last step, under the semi-implicit scheme: the impulse its end within the
// step still owes (contact_end_force) when it pushed at the last step, and what its tangential force took over the
// step (its spring dropped); its history ends.
inline SlotForce ended_contact(const ContactLaw& law, ContactState& c, double overlap, SlotVelocity v, double dt,
                               Dissipation& d) {
  SlotForce out;
  if (c.fn > 0.0) {
    out.fn = contact_end_force(c.fn, law.kn * overlap - c.eta_n * v.vn, dt);
    d.tangential_interval(c.shear, 0.0, c.fs, 0.0, v.vs_moved, slipped_last(law, c.fn, c.fs));
  }
  end_history(c);
  return out;
}

// One law for particle-particle and particle-wall slots (only the geometry differs): the spring, dashpot
// and Coulomb law while touching, history ended otherwise, plus the water drag, which also acts across the
// film. Adds what it dissipated to `d`.
// Under the semi-implicit scheme a touching contact takes its velocity at the step from its own spring-dashpot
// (model/contact_law.h, semi_implicit_velocity) and keeps the law's forces for the next step.
// Inlined into its loops by force: GCC 12 kept the wet one out of line, and the dry one too once the tangential
// ledger was added (5 % more of the bench's instructions than inlined, callgrind on `bench --case pile collapse`).
template <bool kSemiImplicit, bool kWater>
[[gnu::always_inline]] inline SlotForce slot_force(const ContactLaw& law, ContactState& c, double overlap, SlotVelocity v, double dt,
                            InverseMass inv, Dissipation& d) {
  SlotForce out;
  if (overlap > 0.0) {
    ContactVelocity cv = ContactVelocity::lagged(v.vn, v.vs, dt);
    cv.shear_step = v.vs_moved * dt;
    [[maybe_unused]] double eta_n = 0.0, eta_s = 0.0;  // the contact's dashpots, under the semi-implicit scheme
    if constexpr (kSemiImplicit) {
      // A contact that began within the step (the overlap grew linearly from zero) has moved its tangential spring
      // only for the part of the step since the touch, and its dashpots, which start at full strength when it
      // touches, act over only that part of this kick's window [t - dt/2, t + dt/2] and the part of the last one's
      // that it missed: (since + 1/2) of a step. Without both, the touch's phase within a step is a first-order
      // error (for the dashpots, 2 zeta omega0 dt of the impulse).
      const double before = overlap + v.vn_moved * dt;
      double onset = 1.0;
      if (before < 0.0) {
        const double since = overlap / (overlap - before);
        cv.shear_step *= since;
        onset = since + 0.5;
      }
      const double h = 0.5 * dt;
      eta_n = c.eta_n, eta_s = c.eta_s;
      c.eta_n *= onset;  // for this step only (restored below): eta v over that share of the step
      c.eta_s *= onset;
      cv.vn = v.vn = semi_implicit_velocity(v.vn, c.fn, law.kn * overlap, c.eta_n, inv.n, h);
      cv.vs = v.vs = semi_implicit_velocity(v.vs, c.fs, -law.ks * (c.shear + cv.shear_step), c.eta_s, inv.t, h);
      cv.vn_clipped = cv.vn_clipped - h * inv.n * c.fn;  // half a step on without its own force
    }
    const double f_last = c.fn, fs_last = c.fs;
    [[maybe_unused]] const double shear_last = c.shear;
    ContactForce f;
    if constexpr (kSemiImplicit) {
      f = spring_dashpot_coulomb(law, c, overlap, cv, NormalSink{d});
      d.tangential_interval(shear_last, c.shear, fs_last, f.fs, v.vs_moved, f.slipped || slipped_last(law, f_last, fs_last));
    } else {
      f = spring_dashpot_coulomb(law, c, overlap, cv, d);
    }
    out.fn = out.contact_fn = f.fn;
    out.fs = f.fs;
    if constexpr (kSemiImplicit) {
      if (f.fn == 0.0 && f_last > 0.0) out.fn = contact_end_force(f_last, law.kn * overlap - c.eta_n * cv.vn, dt);
      c.eta_n = eta_n;
      c.eta_s = eta_s;
      // The drag below takes the velocity at the step of the branch the law took, not the spring-dashpot's where
      // the contact slipped or was clipped: the slip's (friction about as at the last step), or none of its own
      // force. (At the stick's velocity a slipping contact's drag is first order off, and the ledger with it.)
      if constexpr (kWater) {
        if (f.fn == 0.0) {
          v.vn = cv.vn_clipped;
          v.vs = cv.vs_slipping - 0.5 * dt * inv.t * fs_last;
        } else if (f.slipped) {
          v.vs = cv.vs_slipping;
        }
      }
    }
    c.fn = f.fn;  // for the semi-implicit scheme's next step (its first step is a lagged one)
    c.fs = f.fs;
  } else if constexpr (kSemiImplicit) {
    out = ended_contact(law, c, overlap, v, dt, d);
  } else {
    end_history(c);
  }
  if constexpr (kWater) {
    double dn, ds;
    if constexpr (kSemiImplicit) {
      dn = water_drag_at_step(c.drag, v.vn, v.vn_moved, inv.n, dt);
      ds = water_drag_at_step(c.drag, v.vs, v.vs_moved, inv.t, dt);
    } else {
      dn = water_drag_limited(c.drag, v.vn, inv.n, dt);
      ds = water_drag_limited(c.drag, v.vs, inv.t, dt);
    }
    out.fn += dn;
    out.fs += ds;
    *d.drag_power -= dn * v.vn + ds * v.vs;
  }
  return out;
}

// Rolling resistance on a slot whose contact pushes with fn (none when it does not touch): the torque on i
// (j, if a disk, gets its opposite), booked as dissipated. None either under a law without it (with materials,
// a loop that has rolling resistance for some pairs meets laws without it).
inline double rolling_torque(const ContactLaw& law, double rolling_radius, double fn, double w_rel,
                             double inverse_inertia, Dissipation& lost) {
  if (!(fn > 0.0) || !(law.mu_r > 0.0)) return 0.0;
  const double m = rolling_resistance_torque(law.mu_r, rolling_radius, fn, w_rel, inverse_inertia, lost.dt);
  lost.rolled(m, w_rel);
  return m;
}

inline Dissipation dissipation_for(const ContactLaw& law, double dt, EnergyLedger& ledger, double& drag_power) {
  Dissipation d;
  d.friction = &ledger.friction;
  d.drag_power = &drag_power;
  d.rolling = &ledger.rolling_resistance;
  d.half_ks = 0.5 * law.ks;
  d.dt = dt;
  d.inv_dt = 1.0 / dt;
  return d;
}

// The step's dashpot powers into the ledger, and the drag's.
inline void book(EnergyLedger& l, const Dissipation& d, double& drag_power) {
  l.normal_damping += d.normal * d.dt;
  l.tangential_damping += d.tangential * d.dt;
  l.drag += drag_power * d.dt;
  drag_power = 0.0;
}

// The closest point of a wall element to a disk's centre, as an offset from the centre and its squared
// length; false when the element does not own that point (closest_point_owned). One definition for the
// force loop and the joint handover, so both decide alike whether a slot touches.
struct WallGap {
  double dx, dy, d2;
};
inline bool owned_gap(const WallSegment& s, const std::vector<WallSegment>& all, double px, double py, WallGap& g) {
  SegmentPoint cp;
  if (!closest_point_owned(s, all, px, py, cp)) return false;
  g.dx = cp.cx - px;
  g.dy = cp.cy - py;
  g.d2 = g.dx * g.dx + g.dy * g.dy;
  return true;
}

// Where a wall slot's disk meets its element: the distance d from the centre to the contact along n, the unit
// normal from the particle towards the wall. Behind a solid-sided element's face the overlap exceeds the radius
// (d = -depth) and n points into the solid: the disk is pushed back out.
struct WallNormal {
  double d, nx, ny;
};
inline WallNormal behind_face(const WallSegment& s, double depth) {
  return {-depth, s.open * s.uy, -s.open * s.ux};
}
// In front of it: towards the closest point; with the centre exactly on the element, pushed to its right (a thin
// wall), or out of the solid.
inline WallNormal towards_gap(const WallSegment& s, const WallGap& g) {
  const double d = std::sqrt(g.d2);
  if (d > 0.0) return {d, g.dx / d, g.dy / d};
  return {d, s.open == 0 ? -s.uy : s.open * s.uy, s.open == 0 ? s.ux : -s.open * s.ux};
}

// A disk's velocity (vx, vy, w) as its wall contact sees it, the wall playing partner j at rest: the relative
// velocity of the contact point along n and t, the lever li from the centre.
inline void wall_slot_velocity(double vx, double vy, double w, double nx, double ny, double li, double& vn, double& vs) {
  vn = -(vx * nx + vy * ny);
  vs = -(-vx * ny + vy * nx) - w * li;
}

// The neighbour that a wall element which does not own the closest point to (px, py) has lost it to: the
// previous element past its start, the next one past its end (closest_point_owned's two refusals).
inline std::int32_t lost_to(const WallSegment& s, double px, double py) {
  return (px - s.ax) * s.ux + (py - s.ay) * s.uy <= 0.0 ? s.prev : s.next;
}

// Cundall-Strack history across an element joint. A contact whose point passes from an element to its
// neighbour on the same polyline (prev or next) is one contact: on the step the neighbour takes the closest
// point over, its slot takes over the tangential spring (the scalar along t = (-ny, nx), which is all 2D
// keeps) instead of the old slot dropping it and the new one starting from zero. Called only on the rare
// events where slot `c` has lost ownership while carrying a spring, or begins touching without one.
// Whichever of the two slots comes first in the sorted list finds the other among the particle's later
// slots, which this step has not visited yet (a partner earlier in the list has handled the pair already).
// A valley's two contacts both stay owned, so they never trade; a contact that separates keeps no history.
void carry_across_joint(WallSlot* c, const WallSlot* end, const std::vector<WallSegment>& segments,
                        const ParticleState& state, double reach) {
  const WallSegment& cs = segments[static_cast<std::size_t>(c->seg)];
  if (cs.prev < 0 && cs.next < 0) return;  // a wall of one element
  const auto i = static_cast<std::size_t>(c->i);
  const double px = state.x[i], py = state.y[i], ri = state.radius[i], far = ri + reach;
  const bool leaving = c->contact.shear != 0.0;  // otherwise c begins touching
  const std::int32_t c_lost_to = leaving ? lost_to(cs, px, py) : -1;
  for (WallSlot* n = c + 1; n != end && n->i == c->i; ++n) {
    if (n->seg != cs.prev && n->seg != cs.next) continue;
    if ((n->contact.shear != 0.0) == leaving) continue;  // exactly one of the two carries a spring
    const WallSegment& ns = segments[static_cast<std::size_t>(n->seg)];
    WallGap g;
    const bool n_owned = owned_gap(ns, segments, px, py, g);
    // Leaving: c lost the point to n, which touches now (as the force loop will find it). Beginning: n lost
    // the point to c.
    const bool passes = leaving ? n->seg == c_lost_to && n_owned && !(g.d2 >= far * far) && ri - std::sqrt(g.d2) > 0.0
                                : !n_owned && lost_to(ns, px, py) == c->seg;
    if (passes) {
      std::swap(c->contact.shear, n->contact.shear);  // the spring and the law's last forces: one contact
      std::swap(c->contact.fn, n->contact.fn);
      std::swap(c->contact.fs, n->contact.fs);
      return;
    }
  }
}

// Calls f.template operator()<flags...>() with run-time flags as template arguments: one instantiation of a
// force loop for each combination of the terms it compiles out.
template <bool... kSet, class F>
void with_flags(F&& f) {
  f.template operator()<kSet...>();
}
template <bool... kSet, class F, class... Flags>
void with_flags(F&& f, bool flag, Flags... rest) {
  if (flag) {
    with_flags<kSet..., true>(f, rest...);
  } else {
    with_flags<kSet..., false>(f, rest...);
  }
}

}  // namespace

// The force loops are instantiated per combination of the terms they may skip (water drag, recording walls,
// rolling resistance where some law has it, the per-contact law of the materials' pairs), so that a term a scene
// does not use costs nothing; the run's combination is fixed, so it is chosen once here.
void Simulation::choose_force_loops() {
  const bool water = terms_.water.has_value(), pairs = terms_.has_pairs();
  with_flags([this]<bool kSemiImplicit, bool kWater, bool kRolling, bool kPairs>() {
    pair_loop_ = &Simulation::pair_forces<kSemiImplicit, kWater, kRolling, kPairs>;
    start_pair_loop_ = &Simulation::pair_forces<false, kWater, kRolling, kPairs>;
  }, semi_implicit(), water, terms_.particle_rolling, pairs);
  with_flags([this]<bool kSemiImplicit, bool kWater, bool kRecord, bool kRolling, bool kPairs>() {
    wall_loop_ = &Simulation::wall_forces<kSemiImplicit, kWater, kRecord, kRolling, kPairs>;
    start_wall_loop_ = &Simulation::wall_forces<false, kWater, kRecord, kRolling, kPairs>;
  }, semi_implicit(), water, any_record_, terms_.wall_rolling, pairs);
}

void Simulation::step() {
  detector_.update(state_, terms_.dt);
  std::fill(fx_.begin(), fx_.end(), 0.0);
  std::fill(fy_.begin(), fy_.end(), 0.0);
  std::fill(torque_.begin(), torque_.end(), 0.0);
  if (starting_ && semi_implicit()) {
    (this->*start_pair_loop_)();
    (this->*start_wall_loop_)();
    starting_ = false;
  } else {
    (this->*pair_loop_)();
    (this->*wall_loop_)();
  }
  if (semi_implicit()) {
    terms_.damping ? integrate<true, true>() : integrate<true, false>();
  } else {
    terms_.damping ? integrate<false, true>() : integrate<false, false>();
  }
  ++steps_;
}

template <bool kSemiImplicit, bool kWater, bool kRolling, bool kPairs>
void Simulation::pair_forces() {
  const double dt = terms_.dt;
  const double reach = reach_;
  const double watched = watched_ratio_;
  const ContactLaw& class_law = terms_.particle_particle.law;  // every contact's, in a scene without pairs
  [[maybe_unused]] const InteractionLaw* laws = terms_.materials.particle_particle.data();
  [[maybe_unused]] const std::size_t rows = terms_.materials.rows;
  [[maybe_unused]] const std::uint8_t* mat = state_.material.data();
  const double* x = state_.x.data();
  const double* y = state_.y.data();
  const double* vx = state_.vx.data();
  const double* vy = state_.vy.data();
  const double* w = state_.omega.data();
  [[maybe_unused]] const double* ux = step_vx_.data();  // at the step (kSemiImplicit)
  [[maybe_unused]] const double* uy = step_vy_.data();
  [[maybe_unused]] const double* uw = step_omega_.data();
  const double* r = state_.radius.data();
  [[maybe_unused]] const double* im = state_.inv_mass.data();
  [[maybe_unused]] const double* ii = state_.inv_inertia.data();
  double* fx = fx_.data();
  double* fy = fy_.data();
  double* tq = torque_.data();
  Dissipation lost = dissipation_for(class_law, dt, ledger_, drag_power_);
  for (PairSlot& c : detector_.pairs()) {
    const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double d2 = dx * dx + dy * dy;
    const double touch = r[i] + r[j];
    const double far = touch + reach;
    // Beyond reach: no force, but under the semi-implicit scheme the end's impulse of a contact that pushed.
    const bool beyond = d2 >= far * far;
    if (beyond && !(kSemiImplicit && c.contact.fn > 0.0)) {
      end_history(c.contact);
      continue;
    }
    const double d = std::sqrt(d2);
    double nx = 1.0, ny = 0.0;
    if (d > 0.0) {
      nx = dx / d;
      ny = dy / d;
    }
    const double overlap = touch - d;
    if (overlap > watched * std::min(r[i], r[j])) [[unlikely]] note_event(StepEvent::Kind::deep_overlap, c.i, c.j, false, overlap);
    const double rvx = vx[j] - vx[i], rvy = vy[j] - vy[i];
    // The line of centres turned by more than a right angle in the last step: the disks passed through each
    // other (faster than any step could land in the overlap watch's window).
    if (dx * (dx - dt * rvx) + dy * (dy - dt * rvy) < 0.0) [[unlikely]] note_event(StepEvent::Kind::pair_crossing, c.i, c.j, false, 0.0);
    const double li = r[i] - 0.5 * overlap, lj = r[j] - 0.5 * overlap;
    SlotVelocity v;
    v.vn = v.vn_moved = rvx * nx + rvy * ny;
    v.vs = v.vs_moved = -rvx * ny + rvy * nx - w[i] * li - w[j] * lj;
    if constexpr (kSemiImplicit) {
      const double svx = ux[j] - ux[i], svy = uy[j] - uy[i];
      v.vn = svx * nx + svy * ny;
      v.vs = -svx * ny + svy * nx - uw[i] * li - uw[j] * lj;
    }
    InverseMass inv;
    if constexpr (kWater || kSemiImplicit) {
      inv.n = im[i] + im[j];
      inv.t = inv.n + li * li * ii[i] + lj * lj * ii[j];
    }
    const ContactLaw& law = kPairs ? laws[mat[i] * rows + mat[j]].law : class_law;
    if constexpr (kPairs) lost.half_ks = 0.5 * law.ks;
    const SlotForce f = beyond ? ended_contact(law, c.contact, overlap, v, dt, lost)
                               : slot_force<kSemiImplicit, kWater>(law, c.contact, overlap, v, dt, inv, lost);
    // Force on j: fn n + fs t, t = (-ny, nx); on i the opposite. Both get torque -fs * lever.
    const double fxj = f.fn * nx - f.fs * ny, fyj = f.fn * ny + f.fs * nx;
    fx[j] += fxj;
    fy[j] += fyj;
    fx[i] -= fxj;
    fy[i] -= fyj;
    tq[i] -= f.fs * li;
    tq[j] -= f.fs * lj;
    if constexpr (kRolling) {
      const double m = rolling_torque(law, r[i] * r[j] / touch, f.contact_fn, w[i] - w[j], ii[i] + ii[j], lost);
      tq[i] += m;
      tq[j] -= m;
    }
  }
  book(ledger_, lost, drag_power_);
}

void Simulation::clear_segment_loads() {
  std::fill(seg_fx_.begin(), seg_fx_.end(), 0.0);
  std::fill(seg_fy_.begin(), seg_fy_.end(), 0.0);
  std::fill(seg_moment_.begin(), seg_moment_.end(), 0.0);
}

template <bool kSemiImplicit, bool kWater, bool kRecord, bool kRolling, bool kPairs>
void Simulation::wall_forces() {
  const double dt = terms_.dt;
  const double reach = reach_;
  const double watched = watched_ratio_;
  const ContactLaw& class_law = terms_.particle_wall.law;  // every contact's, in a scene without pairs
  [[maybe_unused]] const InteractionLaw* laws = terms_.materials.particle_wall.data();
  [[maybe_unused]] const std::size_t rows = terms_.materials.rows;
  if constexpr (kRecord) clear_segment_loads();
  Dissipation lost = dissipation_for(class_law, dt, ledger_, drag_power_);
  WallSlot* const end = detector_.wall_pairs().data() + detector_.wall_pairs().size();
  for (WallSlot* slot = detector_.wall_pairs().data(); slot != end; ++slot) {
    WallSlot& c = *slot;
    const auto i = static_cast<std::size_t>(c.i);
    const auto k = static_cast<std::size_t>(c.seg);
    const WallSegment& s = segments_[k];
    const double px = state_.x[i], py = state_.y[i], ri = state_.radius[i];
    // A thin wall: the last step moved the centre by dt v (leapfrog: v is the velocity it moved with), which
    // must not have crossed the element.
    if (s.open == 0 && centre_crossed(s, px, py, dt * state_.vx[i], dt * state_.vy[i])) [[unlikely]] {
      note_event(StepEvent::Kind::wall_crossing, c.i, c.seg, true, 0.0);
    }
    // n from the particle to the wall's closest point; the wall plays partner j, at rest.
    WallGap g;
    if (!owned_gap(s, segments_, px, py, g)) {
      if (c.contact.shear != 0.0) [[unlikely]] carry_across_joint(slot, end, segments_, state_, reach);
      end_history(c.contact);  // what was not carried to the neighbour
      continue;
    }
    const double depth = depth_behind(s, px, py);  // > 0 only behind a solid-sided element's face
    bool beyond = false;
    if (!(depth > 0.0)) {
      const double far = ri + reach;
      beyond = g.d2 >= far * far;  // as for pairs
      if (beyond && !(kSemiImplicit && c.contact.fn > 0.0)) {
        end_history(c.contact);
        continue;
      }
    }
    const WallNormal wn = depth > 0.0 ? behind_face(s, depth) : towards_gap(s, g);
    const double nx = wn.nx, ny = wn.ny;
    const double overlap = ri - wn.d;
    if (overlap > watched * ri) [[unlikely]] note_event(StepEvent::Kind::deep_overlap, c.i, c.seg, true, overlap);
    if (c.contact.shear == 0.0 && overlap > 0.0) [[unlikely]] carry_across_joint(slot, end, segments_, state_, reach);
    const double li = ri - 0.5 * overlap;
    SlotVelocity v;
    wall_slot_velocity(state_.vx[i], state_.vy[i], state_.omega[i], nx, ny, li, v.vn_moved, v.vs_moved);
    v.vn = v.vn_moved, v.vs = v.vs_moved;
    if constexpr (kSemiImplicit) wall_slot_velocity(step_vx_[i], step_vy_[i], step_omega_[i], nx, ny, li, v.vn, v.vs);
    InverseMass inv;  // the wall is immobile
    if constexpr (kWater || kSemiImplicit) {
      inv.n = state_.inv_mass[i];
      inv.t = inv.n + li * li * state_.inv_inertia[i];
    }
    const ContactLaw& law = kPairs ? laws[state_.material[i] * rows + s.material].law : class_law;
    if constexpr (kPairs) lost.half_ks = 0.5 * law.ks;
    const SlotForce f = beyond ? ended_contact(law, c.contact, overlap, v, dt, lost)
                               : slot_force<kSemiImplicit, kWater>(law, c.contact, overlap, v, dt, inv, lost);
    const double fxw = f.fn * nx - f.fs * ny, fyw = f.fn * ny + f.fs * nx;  // force on the wall
    fx_[i] -= fxw;
    fy_[i] -= fyw;
    torque_[i] -= f.fs * li;
    if constexpr (kRolling) {
      torque_[i] += rolling_torque(law, ri, f.contact_fn, state_.omega[i], state_.inv_inertia[i], lost);
    }
    if (kRecord && s.records) record_segment_load(k, fxw, fyw, px + nx * li, py + ny * li);
  }
  book(ledger_, lost, drag_power_);
}

void Simulation::record_segment_load(std::size_t k, double fx, double fy, double cx, double cy) {
  seg_fx_[k] += fx;
  seg_fy_[k] += fy;
  seg_moment_[k] += (cx - seg_base_x_[k]) * fy - (cy - seg_base_y_[k]) * fx;
}

// Leapfrog (Cundall's central differences): v(t+dt/2) = v(t-dt/2) + dt F(t)/m, x(t+dt) = x(t) + dt v(t+dt/2).
// Global damping -C v is taken at mid-step, (v+ + v-)/2, which keeps it unconditionally stable:
// v+ = (v- (1 - c) + dt a) / (1 + c), c = C dt / (2 m).
// The ledger gets the damping's work with that same mid-step velocity, which is what the kinetic energy
// sees (m (v+^2 - v-^2) / 2 = dt F . (v+ + v-) / 2 exactly); gravity's needs nothing here (gravity_work()).
// Under the semi-implicit scheme it also keeps the velocity half a step on, v+ + (v+ - v-) / 2.
template <bool kSemiImplicit, bool kDamping>
void Simulation::integrate() {
  const double dt = terms_.dt;
  const double gx = terms_.gravity.x, gy = terms_.gravity.y;
  [[maybe_unused]] double ct = 0.0, cr = 0.0;
  [[maybe_unused]] bool by_mass = false;  // Cundall's form: C m, D I, so the rates ct, cr are the same for every disk
  if constexpr (kDamping) {
    ct = terms_.damping->translational * 0.5 * dt;
    cr = terms_.damping->rotational * 0.5 * dt;
    by_mass = terms_.damping->mass_proportional;
  }
  const std::size_t n = state_.size();
  double* x = state_.x.data();
  double* y = state_.y.data();
  double* vx = state_.vx.data();
  double* vy = state_.vy.data();
  double* th = state_.angle.data();
  double* w = state_.omega.data();
  const double* im = state_.inv_mass.data();
  const double* ii = state_.inv_inertia.data();
  const std::uint8_t* alive = state_.alive.data();
  [[maybe_unused]] double* ux = step_vx_.data();  // at the step (kSemiImplicit)
  [[maybe_unused]] double* uy = step_vy_.data();
  [[maybe_unused]] double* uw = step_omega_.data();
  [[maybe_unused]] double sum_v2 = 0.0, sum_w2 = 0.0;  // of twice the mid-step velocities, squared
  for (std::size_t i = 0; i < n; ++i) {
    if (im[i] == 0.0 || !alive[i]) continue;  // fixed or removed
    const double ax = fx_[i] * im[i] + gx, ay = fy_[i] * im[i] + gy;
    const double alpha = torque_[i] * ii[i];
    [[maybe_unused]] const double vx0 = vx[i], vy0 = vy[i], w0 = w[i];
    if constexpr (kDamping) {
      const double c = by_mass ? ct : ct * im[i], d = by_mass ? cr : cr * ii[i];
      vx[i] = (vx0 * (1.0 - c) + dt * ax) / (1.0 + c);
      vy[i] = (vy0 * (1.0 - c) + dt * ay) / (1.0 + c);
      w[i] = (w0 * (1.0 - d) + dt * alpha) / (1.0 + d);
      const double sx = vx0 + vx[i], sy = vy0 + vy[i], sw = w0 + w[i];
      // Weighted by the disk's mass and inertia in Cundall's form (its coefficients are C m, D I).
      sum_v2 += (sx * sx + sy * sy) * (by_mass ? 1.0 / im[i] : 1.0);
      sum_w2 += sw * sw * (by_mass ? 1.0 / ii[i] : 1.0);
    } else {
      vx[i] += dt * ax;
      vy[i] += dt * ay;
      w[i] += dt * alpha;
    }
    if constexpr (kSemiImplicit) {
      ux[i] = vx[i] + 0.5 * (vx[i] - vx0);
      uy[i] = vy[i] + 0.5 * (vy[i] - vy0);
      uw[i] = w[i] + 0.5 * (w[i] - w0);
    }
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    th[i] += dt * w[i];
  }
  // C v_mid^2 dt = (C dt / 2) (2 v_mid)^2 / 2, and ct, cr are C dt / 2 and D dt / 2.
  if constexpr (kDamping) ledger_.global_damping += 0.5 * (ct * sum_v2 + cr * sum_w2);
}

// Cold paths of the force loops: keep the first event only. A pair names its smaller disk (the one whose
// radius the ratio is taken of), the other as partner.
void Simulation::note_event(StepEvent::Kind kind, std::int32_t i, std::int32_t partner, bool wall, double overlap) {
  if (event_) return;
  const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(partner);
  const bool j_smaller = !wall && state_.radius[uj] < state_.radius[ui];
  const std::size_t who = j_smaller ? uj : ui;
  StepEvent e;
  e.kind = kind;
  e.particle = static_cast<std::int32_t>(who);
  e.partner = j_smaller ? i : partner;
  e.partner_is_wall = wall;
  e.time = time();
  e.x = state_.x[who];
  e.y = state_.y[who];
  const bool relative = kind == StepEvent::Kind::pair_crossing;
  e.speed = relative ? std::hypot(state_.vx[uj] - state_.vx[ui], state_.vy[uj] - state_.vy[ui])
                     : std::hypot(state_.vx[who], state_.vy[who]);
  e.ratio = overlap / state_.radius[who];
  event_ = e;
}

namespace {
void add_to_book(GravityBook& b, const ParticleState& s, std::size_t i) {
  const double m = s.mass[i];
  b.mx += m * s.x[i];
  b.my += m * s.y[i];
  b.mvx += m * s.vx[i];
  b.mvy += m * s.vy[i];
}
}  // namespace

GravityBook gravity_book(const ParticleState& s) {
  GravityBook b;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.mobile(i)) add_to_book(b, s, i);
  }
  return b;
}

std::int64_t Simulation::remove_outside(Vec2d lo, Vec2d hi) {
  std::int64_t count = 0;
  for (std::size_t i = 0; i < state_.size(); ++i) {
    if (!state_.alive[i]) continue;
    const double x = state_.x[i], y = state_.y[i];
    // A NaN position is not "outside": the watchdog reports it instead of silently removing it.
    if (x < lo.x || x > hi.x || y < lo.y || y > hi.y) {
      ledger_.removed += state_.kinetic_energy(i);
      add_to_book(ledger_.book_removed, state_, i);
      state_.alive[i] = 0;
      state_.vx[i] = state_.vy[i] = state_.omega[i] = 0.0;
      if (semi_implicit()) step_vx_[i] = step_vy_[i] = step_omega_[i] = 0.0;
      detector_.remove_particle(static_cast<std::int32_t>(i));
      ++count;
    }
  }
  removed_ += count;
  return count;
}

std::int64_t Simulation::alive_count() const {
  return std::count(state_.alive.begin(), state_.alive.end(), std::uint8_t{1});
}

ContactMeasure Simulation::measure_contacts() const {
  return terms_.has_pairs() ? tally_contacts<true>() : tally_contacts<false>();
}

// Each contact's springs are its law's: its class's, or with pairs the one its materials pick.
template <bool kPairs>
ContactMeasure Simulation::tally_contacts() const {
  ContactMeasure m;
  const ParticleState& s = state_;
  const auto note = [&](double overlap, double rmin, double kn, double ks, double shear, std::int32_t who) {
    ++m.touching;
    const double ratio = overlap / rmin;
    if (ratio > m.max_overlap_ratio) {
      m.max_overlap_ratio = ratio;
      m.max_overlap_particle = who;
    }
    m.elastic_energy += 0.5 * kn * overlap * overlap + 0.5 * ks * shear * shear;
  };
  for (const PairSlot& c : detector_.pairs()) {
    const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    const double d = std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]);
    const double overlap = s.radius[i] + s.radius[j] - d;
    if (!(overlap > 0.0)) continue;
    const bool i_smaller = s.radius[i] <= s.radius[j];
    const ContactLaw& law = (kPairs ? terms_.pair_law(s.material[i], s.material[j]) : terms_.particle_particle).law;
    note(overlap, std::min(s.radius[i], s.radius[j]), law.kn, law.ks, c.contact.shear, i_smaller ? c.i : c.j);
  }
  for (const WallSlot& c : detector_.wall_pairs()) {
    const auto i = static_cast<std::size_t>(c.i);
    const WallSegment& seg = segments_[static_cast<std::size_t>(c.seg)];
    double overlap = 0.0;
    if (!owned_overlap(seg, segments_, s.x[i], s.y[i], s.radius[i], overlap) || !(overlap > 0.0)) continue;
    const ContactLaw& law = (kPairs ? terms_.wall_law(s.material[i], seg.material) : terms_.particle_wall).law;
    note(overlap, s.radius[i], law.kn, law.ks, c.contact.shear, c.i);
  }
  return m;
}

EnergyMeasure Simulation::measure_energy() const {
  EnergyMeasure e;
  const ParticleState& s = state_;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.mobile(i)) continue;
    e.kinetic += s.kinetic_energy(i);
    e.potential -= s.mass[i] * (terms_.gravity.x * s.x[i] + terms_.gravity.y * s.y[i]);
  }
  return e;
}

void Simulation::begin_ledger() {
  ledger_ = EnergyLedger{};
  ledger_.start = measure_energy().kinetic + measure_contacts().elastic_energy;
  ledger_.book_at_start = gravity_book(state_);
}

// Summed over the steps, gravity's work with the mid-step velocity telescopes: m g . v_mid dt =
// m g . (x(t+dt) - x(t)) - dt/2 m g . (v(t+dt/2) - v(t-dt/2)), for every disk while it was in the domain.
double Simulation::gravity_work() const {
  const GravityBook now = gravity_book(state_), &a = ledger_.book_at_start, &r = ledger_.book_removed;
  const double gx = terms_.gravity.x, gy = terms_.gravity.y, half_dt = 0.5 * terms_.dt;
  const double moved = gx * (now.mx - a.mx + r.mx) + gy * (now.my - a.my + r.my);
  const double sped = gx * (now.mvx - a.mvx + r.mvx) + gy * (now.mvy - a.mvy + r.mvy);
  return moved - half_dt * sped;
}

EnergyLedger Simulation::ledger() const {
  EnergyLedger l = ledger_;
  l.gravity_work = gravity_work();
  return l;
}

namespace {
// What a contact carries from step to step that a checkpoint must keep: its spring, and the law's last forces.
bool has_history(const ContactState& c) { return c.shear != 0.0 || c.fn != 0.0 || c.fs != 0.0; }
template <class History>
void restore_contact(ContactState& c, const History& h) {
  c.shear = h.shear;
  c.fn = h.fn;
  c.fs = h.fs;
}
}  // namespace

void Simulation::restore_history(const std::vector<PairHistory>& pairs, const std::vector<WallHistory>& walls) {
  auto& slots = detector_.pairs();
  for (const PairHistory& h : pairs) {
    PairSlot key;
    key.i = h.i, key.j = h.j;
    auto it = std::lower_bound(slots.begin(), slots.end(), key, pair_less);
    if (it != slots.end() && it->i == h.i && it->j == h.j) restore_contact(it->contact, h);
  }
  auto& wslots = detector_.wall_pairs();
  for (const WallHistory& h : walls) {
    WallSlot key;
    key.i = h.i, key.seg = h.seg;
    auto it = std::lower_bound(wslots.begin(), wslots.end(), key, wall_less);
    if (it != wslots.end() && it->i == h.i && it->seg == h.seg) restore_contact(it->contact, h);
  }
}

void Simulation::restore_step_velocity(std::vector<double> vx, std::vector<double> vy, std::vector<double> omega) {
  if (!semi_implicit() || vx.empty()) return;
  if (vx.size() != state_.size() || vy.size() != state_.size() || omega.size() != state_.size()) {
    throw std::invalid_argument("Simulation: " + std::to_string(vx.size()) + " velocities at the step for " +
                                std::to_string(state_.size()) + " particles");
  }
  step_vx_ = std::move(vx);
  step_vy_ = std::move(vy);
  step_omega_ = std::move(omega);
  starting_ = false;
}

std::vector<PairHistory> Simulation::pair_history() const {
  std::vector<PairHistory> out;
  for (const PairSlot& c : detector_.pairs()) {
    if (has_history(c.contact)) out.push_back({c.i, c.j, c.contact.shear, c.contact.fn, c.contact.fs});
  }
  return out;
}

std::vector<WallHistory> Simulation::wall_history() const {
  std::vector<WallHistory> out;
  for (const WallSlot& c : detector_.wall_pairs()) {
    if (has_history(c.contact)) out.push_back({c.i, c.seg, c.contact.shear, c.contact.fn, c.contact.fs});
  }
  return out;
}

std::unique_ptr<Simulation> make_simulation(const Scene& scene, ParticleState state, double time_origin,
                                            std::int64_t steps) {
  return std::make_unique<Simulation>(ModelTerms::from_scene(scene), build_wall_segments(scene.walls), std::move(state),
                                      time_origin, steps);
}

}  // namespace debrisbox
