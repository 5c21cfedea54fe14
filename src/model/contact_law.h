// The paper's contact law (Table 1, Fig. 1) as pure functions over plain numbers.
// No Box2D, no JSON: the same law serves particle-particle and particle-wall contacts;
// only the geometry that produces (overlap, vn, vs) differs.
//
// Sign conventions (docs/model.md): n points from particle i to its partner j, t = (-n.y, n.x).
// vn, vs are the velocity of j's contact point relative to i's along n and t (vn < 0: approaching).
// The returned fn is the repulsive normal force (>= 0, pushes j along +n and i along -n);
// fs is the tangential force on j along +t (i gets -fs along t). Both particles receive the torque
// -fs * lever, with lever = r - overlap/2 (the contact point is the middle of the overlap).
#pragma once

#include <algorithm>
#include <cmath>

namespace debrisbox {

// The law of one interaction class (particle-particle, particle-wall): springs and friction, the same
// for every contact of the class for the whole run.
struct ContactLaw {
  double kn = 0.0;     // N/m
  double ks = 0.0;     // N/m
  double mu = 0.0;     // Coulomb friction coefficient
  double mu_r = 0.0;   // rolling-resistance coefficient (0: the paper's law, no rolling resistance)
};

// What one contact carries for its lifetime: its coefficients, set when it begins (dashpots from the
// class's values, or from a restitution and the pair's effective mass; the water-drag factor from the
// smaller disk), and its history: the tangential spring, and under the semi-implicit scheme the law's forces
// of the last step (semi_implicit_velocity). Particle and wall contacts carry the same.
struct ContactState {
  double eta_n = 0.0;  // N·s/m
  double eta_s = 0.0;  // N·s/m
  double drag = 0.0;   // CD a rho_w / 2 (0 when dry), kg/m^2 per metre of depth
  double shear = 0.0;  // m, tangential spring elongation (0 when not touching)
  double fn = 0.0;     // N, the law's normal force at the last step (0 when it did not touch)
  double fs = 0.0;     // N, the law's tangential force at the last step, likewise
};

struct ContactForce {
  double fn = 0.0;      // repulsive normal force, N (>= 0)
  double fs = 0.0;      // tangential force on j along t, N
  bool slipped = false;  // the Coulomb cap set fs
};

// Damping ratio for a restitution coefficient e of the linear spring-dashpot:
// e = exp(-pi zeta / sqrt(1 - zeta^2))  <=>  zeta = -ln e / sqrt(pi^2 + ln^2 e).
inline double damping_ratio_from_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

// The restitution the linear spring-dashpot with the no-tension clip (Fn = max(kn d - eta_n vn, 0)) gives for a
// scene's e (converted to a damping ratio as above, for the textbook unclipped contact): the force reaches zero
// before the overlap does, at omega_d t = phi with tan phi = -2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2), and the
// disk leaves with the velocity it has then, e_clip = exp(-beta phi) (beta sin phi - cos phi), beta = zeta /
// sqrt(1 - zeta^2). Livelier than e: 0.1 gives 0.18, 0.5 gives 0.57, 0.9 gives 0.91.
inline double clipped_restitution(double e) {
  const double zeta = damping_ratio_from_restitution(e);
  const double beta = zeta / std::sqrt(1.0 - zeta * zeta);
  const double phi = M_PI - std::atan2(2.0 * zeta * std::sqrt(1.0 - zeta * zeta), 1.0 - 2.0 * zeta * zeta);
  return std::exp(-beta * phi) * (beta * std::sin(phi) - std::cos(phi));
}

// Dashpot coefficient 2 zeta sqrt(m_eff k) for a spring k and an effective mass m_eff.
inline double dashpot_for_damping_ratio(double zeta, double m_eff, double k) {
  return 2.0 * zeta * std::sqrt(m_eff * k);
}

// What a caller that does not count energy passes as the `sink` of spring_dashpot_coulomb.
struct NoEnergySink {
  void clipped(double /*spring_force*/, double /*vn*/, double /*shear_before*/) {}
  void pushed(double /*eta_n*/, double /*vn*/) {}
  void stuck(double /*eta_s*/, double /*vs*/) {}
  void slipped(double /*shear_before*/, double /*shear_after*/, double /*fs*/, double /*vs*/) {}
};

// The relative velocity at the step, along n or t, of a touching contact under the semi-implicit scheme
// (sim/simulation.h, "The velocity at the step"): the mean of the velocities before and after the step as this
// contact's own spring-dashpot makes them, the trapezoidal rule (Crank-Nicolson) on its dashpot, with the other
// forces on its two disks taken as they were at the last step. With h = dt/2 and w the pair's inverse effective
// mass along the direction (the relative velocity changes by w f dt under the contact's force f),
//   v = v_moved + h (a_others + w (f_spring - eta v))
//     = (v_predicted - h w f_last + h w f_spring) / (1 + h w eta),
// where v_predicted = v_moved + h a_last is the velocity half a step on at the last step's accelerations (all the
// forces of the last step, this contact's f_last among them, so that subtracting h w f_last leaves the others).
// f_spring is the spring's force now: kn overlap along n, -ks s along t (s advanced already). For a lone contact
// the others are nothing and v is exactly (v(t - dt/2) + v(t + dt/2)) / 2: the contact's restitution and
// duration come out second order with a small constant, and its own dashpot cannot destabilise it.
inline double semi_implicit_velocity(double v_predicted, double f_last, double f_spring, double eta,
                                     double inverse_mass, double half_dt) {
  const double hw = half_dt * inverse_mass;
  return (v_predicted + hw * (f_spring - f_last)) / (1.0 + hw * eta);
}

// The normal force the semi-implicit step applies where a contact's force falls to zero within the step before
// (the contact's end: clipped, or out of touch). The leapfrog's kick at step t holds F(t) over [t - dt/2, t + dt/2],
// which for a force falling linearly through zero is exact only if the negative, clipped part is counted: where
// the force reached zero at tau after the last step, between the last step's law force f_last > 0 and this step's
// trial force f_trial <= 0 (the spring and dashpot without the clip), the two kicks around the zero miss
//   slope (dt/2 - tau)^2 / 2,  slope = (f_last - f_trial) / dt,
// of impulse (before dt/2 the last kick counted the negative part; after it, this one drops the positive part).
// Returned as the force that gives it over this step. Second order (at most slope dt^2 / 8), but for a lightly
// damped contact at a large step it is most of the restitution's error: e = 0.9 at dt/dt_c = 0.2, 2.9 % without,
// 0.04 % with (docs/verification.md).
inline double contact_end_force(double f_last, double f_trial, double dt) {
  const double slope = (f_last - f_trial) / dt;
  const double tau = f_last / slope;
  const double miss = 0.5 * dt - tau;
  return 0.5 * slope * miss * miss / dt;
}

// The velocities one step of the law takes, as the scheme estimates the velocity at the step t (sim/simulation.h,
// "The velocity at the step"). The leapfrog moves the disks with v(t - dt/2), so `shear_step`, how far the contact
// point moved along t over the last step, vs(t - dt/2) dt, is exact for the positions at t and advances the
// tangential spring; the others are velocities at t itself. What the contact's own force is changes them under the
// semi-implicit scheme, so there is one for each branch of the law: with its spring-dashpot acting (vn, vs: the
// dashpots and the slip's trial force), with its normal force clipped to nothing (what the dropped spring worked
// against), and slipping (what friction works against, the slip force about as it was at the last step).
struct ContactVelocity {
  double vn = 0.0, vs = 0.0;
  double vn_clipped = 0.0;
  double vs_slipping = 0.0;
  double shear_step = 0.0;  // m
  // The lagged scheme's: v(t - dt/2) for all of them.
  static ContactVelocity lagged(double vn, double vs, double dt) { return {vn, vs, vn, vs, vs * dt}; }
};

// One step of the spring-dashpot-Coulomb law for a touching contact (overlap > 0), with the contact's
// dashpots, at the velocities `v` (above): `c.shear` += v.shear_step.
// Normal: fn = max(kn overlap - eta_n vn, 0) (no tension).
// Tangential (Cundall-Strack): trial fs = -(ks s + eta_s vs); when |fs| > mu fn the contact slips:
// fs = mu fn in the direction of the trial force, s is rescaled so that the spring alone carries it
// (s = -fs/ks), and the dashpot adds nothing while slipping.
// `sink` hears which branch the law took, with what the energy ledger needs to count it (the branches are
// the law's own, so that counting costs no test of its own): clipped (no force: the spring force kn overlap
// at v.vn_clipped does no work, and the tangential history, shear_before, ends), pushed (the normal dashpot
// eta_n at v.vn), stuck (the tangential dashpot eta_s at v.vs), slipped (the spring from shear_before to
// shear_after, the force fs at v.vs_slipping).
template <class Sink = NoEnergySink>
inline ContactForce spring_dashpot_coulomb(const ContactLaw& law, ContactState& c, double overlap,
                                           const ContactVelocity& v, Sink&& sink = Sink{}) {
  ContactForce f;
  const double spring = law.kn * overlap;
  f.fn = spring - c.eta_n * v.vn;
  if (f.fn <= 0.0) {
    // Separating faster than the spring pushes: no tension, hence no friction either.
    f.fn = 0.0;
    sink.clipped(spring, v.vn_clipped, c.shear);
    c.shear = 0.0;
    return f;
  }
  sink.pushed(c.eta_n, v.vn);
  const double before = c.shear;
  c.shear += v.shear_step;
  const double trial = -(law.ks * c.shear + c.eta_s * v.vs);
  const double limit = law.mu * f.fn;
  if (std::abs(trial) > limit) {
    f.fs = std::copysign(limit, trial);
    f.slipped = true;
    c.shear = law.ks > 0.0 ? -f.fs / law.ks : 0.0;
    sink.slipped(before, c.shear, f.fs, v.vs_slipping);
  } else {
    f.fs = trial;
    sink.stuck(c.eta_s, v.vs);
  }
  return f;
}

// Water drag of paper eqs. 3-4 along one direction: magnitude CD a rho_w v^2 / 2, always opposing
// the relative velocity v (repulsive while approaching, holding back while separating).
// `half_cd_a_rho` = CD * a * rho_w / 2 with a = 2r the projected area per unit depth.
inline double water_drag(double half_cd_a_rho, double v) { return -half_cd_a_rho * v * std::abs(v); }

// The same drag as the step applies it, limited so that over one step it can at most stop the pair's
// relative motion along the direction, never reverse it: `inverse_mass` is the pair's inverse effective mass
// along that direction (1/mi + 1/mj normally, plus l^2/I for each disk tangentially), so a force f changes
// the relative velocity by f dt inverse_mass. The explicit term k v|v| overshoots once k |v| dt inverse_mass
// exceeds 1 (it reverses v, and beyond 2 it amplifies it: a stiff drag blows up); the cap then takes the
// force that stops v in that step, the stiff limit of the drag's own decay. Below the cap it is the explicit
// term exactly, so wherever the explicit term does not overshoot, nothing changes (docs/model.md).
// This is the lagged scheme's drag, where the velocity at the step is the one the step changes, v(t - dt/2).
inline double water_drag_limited(double half_cd_a_rho, double v, double inverse_mass, double dt) {
  const double f = water_drag(half_cd_a_rho, v);
  if (half_cd_a_rho * std::abs(v) * dt * inverse_mass <= 1.0) return f;
  return -v / (dt * inverse_mass);
}

// The drag of the semi-implicit scheme: the explicit term at the velocity at the step, v_step, bounded by what
// the step does to the velocity it changes, v_moved = v(t - dt/2): it may slow v_moved down, at most to rest
// within the step, never reverse it nor push it on. Where the two velocities agree in sign and the drag is not
// stiff, that is the explicit term exactly; in the stiff limit it is water_drag_limited's stop. (A cap on v_step
// instead would leave the stiff limit marginal: the velocity at the step overshoots, the stop takes it back, and
// the two alternate without decay.) `inverse_mass` > 0.
inline double water_drag_at_step(double half_cd_a_rho, double v_step, double v_moved, double inverse_mass, double dt) {
  const double f = water_drag(half_cd_a_rho, v_step);
  const double stop = -v_moved / (dt * inverse_mass);
  return v_moved > 0.0 ? std::clamp(f, stop, 0.0) : std::clamp(f, 0.0, stop);
}

// Rolling resistance, an optional term the paper does not have (its reference 7 is a "modified" DEM; this
// is the common modification): a touching contact resists the relative rotation of its two disks,
// w_rel = w_i - w_j (a wall: w_i), with a torque of at most mu_r R fn, R = r_i r_j / (r_i + r_j) the pair's
// rolling radius (a wall: r_i), opposing w_rel (the constant-torque model, "type A" of Ai et al. 2011,
// Powder Technol. 206: 269). Returns the torque on i; j gets its opposite.
// A constant torque at w_rel = 0 has no sign, and an explicit step would flip w_rel back and forth around 0
// (the model's known chatter at rest). So the torque is capped at the one that brings w_rel to 0 within the
// step, |w_rel| / (dt (1/I_i + 1/I_j)) (`inverse_inertia` = 1/I_i + 1/I_j), and it never does positive work.
// A disk it holds against another torque tau then creeps at the spin dt tau / I that tau adds between two
// steps, instead of rocking: first order in dt (2 g sin θ dt on an incline, 1 mm/s at dt = 1e-4 s).
// Analytic checks (tests/physics/rolling_test.cpp): a disk rolling on a level wall decelerates at
// (2/3) mu_r g; on an incline it rolls off at (2/3) g (sin θ - mu_r cos θ) and stays put when tan θ < mu_r.
inline double rolling_resistance_torque(double mu_r, double rolling_radius, double fn, double w_rel,
                                        double inverse_inertia, double dt) {
  const double limit = mu_r * rolling_radius * fn;
  const double stop = std::abs(w_rel) / (dt * inverse_inertia);
  return -std::copysign(std::min(limit, stop), w_rel);
}

}  // namespace debrisbox
