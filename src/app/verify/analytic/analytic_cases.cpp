#include "app/verify/analytic/analytic_cases.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "common/format.h"
#include "common/line_fit.h"
#include "model/contact_law.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "sim/model_terms.h"
#include "sim/simulation.h"

namespace debrisbox {

namespace {

constexpr double kR = 0.3, kDensity = 2500.0, kKn = 9e6, kKs = 3e6, kG = 9.81;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kMass = kDensity * M_PI * kR * kR;  // 706.86 kg per metre of depth
const double kInertia = 0.5 * kMass * kR * kR;
const double kTheta = 30.0 * M_PI / 180.0;

std::string short_num(double v) { return format_double(v, "%g"); }

// What a case is run with: Δt/Δt_c and the scheme the velocity-dependent terms take the velocity at the step by.
struct CaseRun {
  double ratio = 0.0;
  VelocityScheme scheme = VelocityScheme::semi_implicit;
};

// The order of a quantity that the dashpots, the slip or the drag shape: the scheme's.
int shaped_order(const CaseRun& run) { return run.scheme == VelocityScheme::semi_implicit ? 2 : 1; }

// A case's scene as loaded, the state it starts from (which a case may still adjust: positions that depend
// on Δt) and Δt = ratio Δt_c, Δt_c from step_limit for the scene's lightest mobile disk as `check` computes it
// (the same for both schemes).
struct CaseScene {
  Scene scene;
  ParticleState state;
  double dt = 0.0;
};

CaseScene case_scene(const std::string& json, const CaseRun& run) {
  CaseScene c{load_scene_text(json, "verify.json"), {}, 0.0};
  c.state = initial_state(c.scene);
  double m_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.state.size(); ++i) {
    if (c.state.mobile(i)) m_min = std::min(m_min, c.state.mass[i]);
  }
  c.dt = run.ratio * step_limit(ModelTerms::from_scene(c.scene), m_min).critical;
  c.scene.time.dt = c.dt;
  c.scene.integration.scheme = run.scheme;
  return c;
}

std::unique_ptr<Simulation> start(const CaseScene& c) { return make_simulation(c.scene, c.state); }

// The law block of a scene: both classes alike, dashpots from a restitution.
std::string law_json(double mu, double restitution) {
  const std::string law =
      R"({"kn": 9e6, "ks": 3e6, "mu": )" + format_exact(mu) + R"(, "restitution": )" + format_exact(restitution) + "}";
  return R"("contact": {"particle_particle": )" + law + R"(, "particle_wall": )" + law + "}";
}

// Time dt and output interval are placeholders: case_scene sets dt, and a Simulation never reads the rest.
const char* const kTimeJson = R"("time": {"dt": 1e-4, "end": 10, "output_interval": 0.01})";

const char* const kConstantForces = "no dt error: every force is constant in the measured phase, so the errors are rounding";

AnalyticResult result(const std::string& case_name, const std::string& quantity, const std::string& closed_form,
                      const CaseRun& run, double dt, double expected, double measured, int order, std::string note = {}) {
  AnalyticResult r;
  r.scheme = scheme_name(run.scheme);
  r.case_name = case_name;
  r.quantity = quantity;
  r.closed_form = closed_form;
  r.dt_ratio = run.ratio;
  r.dt = dt;
  r.expected = expected;
  r.measured = measured;
  r.error = std::abs(measured - expected) / std::abs(expected);
  r.expected_order = order;
  r.order_note = note.empty() && order == 0 ? kConstantForces : std::move(note);
  return r;
}

// A gap that the pair closes at speed v in a whole number of steps and a half: the contact then begins
// exactly half way between two steps, whatever Δt, so the jump of the dashpot force at first touch (η v) is
// integrated to second order and the errors converge smoothly instead of varying with the phase of the
// first touch against the step grid. About 5 mm.
double half_step_gap(double v, double dt) { return v * dt * (std::ceil(0.005 / (v * dt)) + 0.5); }

// The linear spring-dashpot impact with the no-tension clip, for an effective mass m arriving at normal speed
// v: m δ'' = -fn, fn = kn δ + η δ', δ(0) = 0, δ'(0) = v, with η = 2 ζ sqrt(m kn) and ζ from the scene's
// restitution (model/contact_law.h). δ = v/ωd e^(-a t) sin(ωd t), a = ζ ω0. The force reaches zero before
// the overlap does, at ωd t_c = φ, tan φ = -2 ζ sqrt(1 - ζ²) / (1 - 2 ζ²), and the pair leaves with
//   e_clip = exp(-β φ) (β sin φ - cos φ),  β = ζ / sqrt(1 - ζ²).
struct ClippedImpact {
  double m, v, zeta, w0, a, wd, phi, t_c, e, eta;

  ClippedImpact(double restitution, double m_eff, double speed) : m(m_eff), v(speed) {
    zeta = damping_ratio_from_restitution(restitution);
    w0 = std::sqrt(kKn / m);
    a = zeta * w0;
    wd = w0 * std::sqrt(1.0 - zeta * zeta);
    phi = M_PI - std::atan2(2.0 * zeta * std::sqrt(1.0 - zeta * zeta), 1.0 - 2.0 * zeta * zeta);
    t_c = phi / wd;
    const double beta = zeta / std::sqrt(1.0 - zeta * zeta);
    e = std::exp(-beta * phi) * (beta * std::sin(phi) - std::cos(phi));
    eta = dashpot_for_damping_ratio(zeta, m, kKn);
  }
  double overlap(double t) const { return v / wd * std::exp(-a * t) * std::sin(wd * t); }
  double overlap_rate(double t) const {
    return v * std::exp(-a * t) * (std::cos(wd * t) - a / wd * std::sin(wd * t));
  }
  // ∫ fn δ dt over the contact = kn ∫ δ² dt + η δ(t_c)²/2 (δ(0) = 0), with
  //   ∫0^T e^(-2at) sin²(ωd t) dt = [(1 - e^(-2aT)) / (2a) - C] / 2,
  //   C = ∫0^T e^(-2at) cos(2 ωd t) dt = [e^(-2aT) (b sin 2bT - a cos 2bT) + a] / (2 (a² + b²)), b = ωd.
  double load_times_overlap() const {
    const double T = t_c, b = wd, decay = std::exp(-2.0 * a * T);
    const double c = (decay * (b * std::sin(2.0 * b * T) - a * std::cos(2.0 * b * T)) + a) / (2.0 * (a * a + b * b));
    const double squared = (v / wd) * (v / wd) * 0.5 * ((1.0 - decay) / (2.0 * a) - c);
    const double end = overlap(T);
    return kKn * squared + eta * end * end / 2.0;
  }
};

// --- restitution and contact duration: a head-on pair (m_eff = m/2), no gravity ---------------------------

std::vector<AnalyticResult> restitution_case(double e, const CaseRun& run) {
  const std::string json = R"({"gravity": [0, 0],
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "velocity": [0.5, 0]},
                           {"position": [0.7, 0], "radius": 0.3, "velocity": [-0.5, 0]}]},
    )" + law_json(0.1, e) + ",\n" + kTimeJson + "}";
  CaseScene c = case_scene(json, run);
  const double v = 1.0, gap = half_step_gap(v, c.dt);
  c.state.x[1] = 2.0 * kR + gap;
  auto sim = start(c);
  const ClippedImpact impact(e, kMass / 2.0, v);
  const ParticleState& s = sim->state();
  // The normal force the next step computes from this state (x at t, the velocity at t as the scheme takes it:
  // under the semi-implicit scheme the contact's own, from the velocity half a step on and its last force),
  // before the clip: its zero crossing, interpolated between the two steps around it, ends the contact.
  const std::vector<double>& u = sim->step_vx();
  const auto trial = [&] {
    const double overlap = 2.0 * kR - (s.x[1] - s.x[0]);
    double vn = u[1] - u[0];
    if (run.scheme == VelocityScheme::semi_implicit) {
      double f_last = 0.0;
      for (const PairHistory& h : sim->pair_history()) f_last = h.fn;
      vn = semi_implicit_velocity(vn, f_last, kKn * std::max(overlap, 0.0), impact.eta, 2.0 / kMass, 0.5 * c.dt);
    }
    return std::pair{overlap, kKn * overlap - impact.eta * vn};
  };
  double t_end = kNaN, previous = 0.0, t_previous = 0.0;
  bool touched = false;
  const auto max_steps = static_cast<long>((gap / v + 3.0 * impact.t_c) / c.dt) + 10;
  for (long k = 0; k < max_steps; ++k) {
    sim->step();
    const auto [overlap, force] = trial();
    touched = touched || overlap > 0.0;
    if (touched && std::isnan(t_end) && force <= 0.0) {
      t_end = t_previous + c.dt * previous / (previous - force);
    }
    if (!std::isnan(t_end) && overlap < 0.0) {
      // Apart. The semi-implicit scheme gives a contact that ends between two steps the impulse its end still
      // owes at the next one (model/contact_law.h, contact_end_force): the pair leaves after that step (under
      // the lagged scheme the step changes nothing).
      sim->step();
      break;
    }
    previous = force;
    t_previous = sim->time();
  }
  const std::string name = "restitution e=" + short_num(e);
  // With light damping the lag's first-order term is small (4.6e-5 at 0.01 for e = 0.9) and the truncation
  // at the contact's end shows: the last kick holds the force over a whole step while it falls to zero inside
  // it, which costs up to |dfn/dt| Δt²/8 of impulse, (ω0 Δt)²/8 of e, by an amount that changes with where
  // the end falls between two steps. The semi-implicit scheme gives that impulse back (contact_end_force), exactly
  // for a force linear through zero; what remains is below 5e-4 and scatters above dt/dt_c ~ 0.05.
  const bool light = e > 0.7 && run.scheme == VelocityScheme::lagged;
  const bool light_semi = e > 0.7 && run.scheme == VelocityScheme::semi_implicit;
  const std::string e_note = light ? "first order (the dashpot's lag) only below dt/dt_c ~ 0.003; above, the end of the "
                                     "contact falling between steps adds up to (omega0 dt)^2/8, varying with dt: the errors scatter"
                             : light_semi ? "second order below dt/dt_c ~ 0.05; above, the errors (below 5e-4) scatter with where the "
                                            "contact's end falls between steps"
                                          : "";
  const std::string t_note = light ? "first order (lag) plus the leapfrog's second-order frequency error of the same sign: "
                                     "a slope between 1 and 2 over 0.01..0.2"
                                   : "";
  const std::string of = " (zeta " + format_double(impact.zeta, "%.4f") + " from e = " + short_num(e) + ", m_eff = m/2)";
  return {result(name, "restitution e=" + short_num(e),
                 "e_clip = exp(-b phi)(b sin phi - cos phi), b = zeta/sqrt(1-zeta^2), tan phi = -2 zeta sqrt(1-zeta^2)/(1-2 zeta^2)" + of,
                 run, c.dt, impact.e, (s.vx[1] - s.vx[0]) / v, shaped_order(run), e_note),
          result(name, "contact duration e=" + short_num(e), "t_c = phi/omega_d, omega_d = sqrt(kn/m_eff) sqrt(1-zeta^2)" + of,
                 run, c.dt, impact.t_c, t_end - gap / v, shaped_order(run), t_note)};
}

// --- a disk on a 30 degree incline (one wall element), rolling or sliding ------------------------------------
//
// The model's lever is L = r - δ/2 (the contact point is the middle of the overlap), δ = m g cos θ / kn the
// static overlap (6.7e-4 m, so L = 0.99889 r). With it, rolling (v = ω L) gives
//   a = g sin θ / (1 + I/(m L²)) = g sin θ / (1 + r²/(2 L²))   (2/3 g sin θ when L = r; 7.4e-4 lower),
// and sliding (μ < tan θ / 3) gives a = g (sin θ - μ cos θ) and the angular acceleration α = μ m g cos θ L / I
// = 2 μ g cos θ L / r². Accelerations are least-squares slopes over 0.5 .. 1.5 s: the rolling disk's
// tangential spring has to load first, an overdamped transient (damping ratio √3 ζ = 1.2 with e = 0.05,
// slowest rate ~60/s) that is below 1e-13 of the motion by 0.5 s.

struct InclineMotion {
  double a = 0.0;      // m/s² along the slope
  double alpha = 0.0;  // |angular acceleration|, rad/s²
  double dt = 0.0;
};

double incline_overlap() { return kMass * kG * std::cos(kTheta) / kKn; }
double incline_lever() { return kR - 0.5 * incline_overlap(); }

InclineMotion run_incline(double mu, double x0, const CaseRun& run) {
  const double ux = std::cos(kTheta), uy = -std::sin(kTheta), nx = -uy, ny = ux;
  const double d = incline_overlap();
  const double px = x0 + 2.0 * ux + (kR - d) * nx, py = 2.0 * uy + (kR - d) * ny;
  const std::string json = R"({"gravity": [0, -9.81],
    "particles": {"list": [{"position": [)" + format_exact(px) + ", " + format_exact(py) + R"(], "radius": 0.3}]},
    "geometry": {"walls": [{"name": "incline", "points": [[)" + format_exact(x0) + ", 0], [" +
                           format_exact(x0 + 60.0 * ux) + ", " + format_exact(60.0 * uy) +
                           R"(]], "element_length": 1000}]},
    )" + law_json(mu, 0.05) + ",\n" + kTimeJson + "}";
  const CaseScene c = case_scene(json, run);
  auto sim = start(c);
  const ParticleState& s = sim->state();
  std::vector<double> t, v, w;
  while (sim->time() < 1.5 - 1e-9) {
    sim->step();
    if (sim->time() >= 0.5 - 1e-9) {
      t.push_back(sim->time());
      v.push_back(s.vx[0] * ux + s.vy[0] * uy);
      w.push_back(s.omega[0]);
    }
  }
  return {fit_line(t, v).slope, std::abs(fit_line(t, w).slope), c.dt};
}

const char* const kLeverNote = ", L = r - delta/2, delta = m g cos(theta)/kn";

std::vector<AnalyticResult> incline_rolling_case(double x0, const CaseRun& run) {
  const InclineMotion got = run_incline(0.5, x0, run);
  const double lever = incline_lever();
  const double a = kG * std::sin(kTheta) / (1.0 + kR * kR / (2.0 * lever * lever));
  const std::string far = x0 != 0.0 ? " 10 km" : "";
  return {result("incline rolling" + far, "incline rolling acceleration" + (x0 != 0.0 ? std::string(", 10 km from the origin") : ""),
                 std::string("a = g sin(theta)/(1 + r^2/(2 L^2)), theta = 30 deg, mu = 0.5") + kLeverNote +
                     " (2/3 g sin(theta) for L = r)",
                 run, got.dt, a, got.a, 0)};
}

std::vector<AnalyticResult> incline_sliding_case(double x0, const CaseRun& run) {
  constexpr double kMu = 0.1;
  const InclineMotion got = run_incline(kMu, x0, run);
  const double a = kG * (std::sin(kTheta) - kMu * std::cos(kTheta));
  const double alpha = 2.0 * kMu * kG * std::cos(kTheta) * incline_lever() / (kR * kR);
  const std::string far = x0 != 0.0 ? " 10 km" : "";
  const std::string where = x0 != 0.0 ? ", 10 km from the origin" : "";
  const std::string name = "incline sliding" + far;
  return {result(name, "incline sliding acceleration" + where, "a = g (sin(theta) - mu cos(theta)), theta = 30 deg, mu = 0.1",
                 run, got.dt, a, got.a, 0),
          result(name, "incline sliding angular acceleration" + where,
                 std::string("alpha = 2 mu g cos(theta) L / r^2, mu = 0.1") + kLeverNote, run, got.dt, alpha, got.alpha, 0)};
}

// --- slide-to-roll: a disk launched without spin along a floor ----------------------------------------------
//
// Friction μ m g acts at the contact point, a lever L = r - δ/2 below the centre (δ = m g / kn, the static
// overlap it starts at): v' = -μ g, ω' = -μ m g L / I. The contact point's slip v + ω L vanishes at
//   t = v0 / (μ g (1 + 2 L²/r²))   (v0 / (3 μ g) for L = r),
// and the angular momentum about the contact point, m v L + I ω, is conserved throughout (every contact force
// passes through it or acts at it), so the disk rolls on at v = v0 / (1 + r²/(2 L²)) (2 v0 / 3 for L = r).
// While it slips every force is constant, so the step reproduces the motion exactly. A scene's velocity is the
// leapfrog's v(-Δt/2): the disk was released half a step before t = 0, and its slip stops at t - Δt/2. The slip
// is read at each step as the law computes it (x at t, the velocity at the step as the scheme takes it) and its
// zero crossing interpolated between the two steps around it. The semi-implicit scheme starts from the velocity
// half a step on at the last step's accelerations, which is exact under constant forces, so it meets t - Δt/2 to rounding; the lagged scheme sees the slip of half a step
// before and stops it half a step late, at t: a first-order error, Δt/2 (before 0.6 that lateness and the
// release half a step early were both left out of the closed form, and cancelled). The speed is read at 1.5 s,
// once the tangential spring that takes over at the transition has relaxed (rate ~60/s): the angular momentum
// about the contact point does not depend on when the slip stopped, so both schemes meet it to rounding.

std::vector<AnalyticResult> slide_to_roll_case(const CaseRun& run) {
  constexpr double kMu = 0.2, kV0 = 2.0;
  const double d = kMass * kG / kKn, lever = kR - 0.5 * d, lambda2 = lever * lever / (kR * kR);
  const std::string json = R"({"gravity": [0, -9.81],
    "particles": {"list": [{"position": [0, )" + format_exact(kR - d) + R"(], "radius": 0.3, "velocity": [)" +
                           format_exact(kV0) + R"(, 0]}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [100, 0]], "element_length": 1000}]},
    )" + law_json(kMu, 0.05) + ",\n" + kTimeJson + "}";
  const CaseScene c = case_scene(json, run);
  auto sim = start(c);
  const ParticleState& s = sim->state();
  const std::vector<double>&u = sim->step_vx(), &uw = sim->step_omega();
  const auto slip = [&] { return u[0] + uw[0] * (kR - 0.5 * (kR - s.y[0])); };
  double previous = slip(), t_previous = 0.0, t_roll = kNaN;
  while (sim->time() < 1.5 - 1e-9) {
    sim->step();
    const double now = slip();
    if (std::isnan(t_roll) && now <= 0.0) t_roll = t_previous + c.dt * previous / (previous - now);
    previous = now;
    t_previous = sim->time();
  }
  const std::string note = ", L = r - delta/2, delta = m g/kn, v0 = 2 m/s, mu = 0.2";
  const bool lagged = run.scheme == VelocityScheme::lagged;
  return {result("slide-to-roll", "slide-to-roll time",
                 "t = v0/(mu g (1 + 2 L^2/r^2)) - dt/2" + note + ", released at -dt/2 (v0/(3 mu g) for L = r)", run, c.dt,
                 kV0 / (kMu * kG * (1.0 + 2.0 * lambda2)) - 0.5 * c.dt, t_roll, lagged ? 1 : 0,
                 lagged ? "first order: the lagged slip stops half a step late, dt/2 exactly" : ""),
          result("slide-to-roll", "slide-to-roll final speed", "v = v0/(1 + r^2/(2 L^2))" + note + " (2 v0/3 for L = r)",
                 run, c.dt, kV0 * 2.0 * lambda2 / (1.0 + 2.0 * lambda2), s.vx[0], 0)};
}

// --- oblique impact on a wall (a floor), no gravity -----------------------------------------------------------
//
// A disk arrives with tangential velocity vt and normal speed vn = 1 m/s, no spin, at a wall class with e = 0.5
// (m_eff = m). The normal motion is the clipped impact whatever happens tangentially (a flat wall), with
// normal impulse P = m (1 + e_clip) vn.
// Sliding branch (vt = 1 m/s, μ = 0.1: the slip v + ω L would need 3 μ (1 + e) vn = 0.45 m/s to stop, and the
// dashpot exceeds μ fn from the first touch since vt > μ sqrt(kn/ks) vn): friction is μ fn for the whole contact,
//   Δv_t = -μ (1 + e_clip) vn,
//   Δω = -(μ / I) ∫ fn L dt = -(μ / I) (r P - ∫ fn δ dt / 2)   with the model's lever L = r - δ/2,
// ∫ fn δ dt in closed form (ClippedImpact): the lever shortens by up to δ_max/2 = 4.4 mm, 1.5 % of r.
// Sticking branch (vt = 0.2 m/s, μ = 0.5): rigid-body theory stops the contact point (Δv_t = -vt/3); the model
// does not, because its tangential spring (period equal to the normal one, since ks/kn = 1/3 for a disk) gives
// back what it stored, and as fn falls to zero at the end the contact slips again. That has no closed form:
// the reference is the model's continuous-time solution (oblique_impact_reference).

struct Oblique {
  double dvt = 0.0, domega = 0.0, dt = 0.0;
};

Oblique run_oblique(double vt, double mu, const CaseRun& run) {
  constexpr double kVn = 1.0;
  const std::string json = R"({"gravity": [0, 0],
    "particles": {"list": [{"position": [0, 0.31], "radius": 0.3, "velocity": [)" + format_exact(vt) + ", " +
                           format_exact(-kVn) + R"(]}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [50, 0]], "element_length": 1000}]},
    )" + law_json(mu, 0.5) + ",\n" + kTimeJson + "}";
  CaseScene c = case_scene(json, run);
  c.state.y[0] = kR + half_step_gap(kVn, c.dt);
  auto sim = start(c);
  const ParticleState& s = sim->state();
  bool touched = false;
  const auto max_steps = static_cast<long>(0.2 / c.dt) + 10;  // the contact lasts 0.025 s
  for (long k = 0; k < max_steps; ++k) {
    sim->step();
    touched = touched || s.y[0] < kR;
    if (touched && s.y[0] > kR) {
      sim->step();  // the end's impulse, owed at the step after it (restitution_case says why)
      break;
    }
  }
  return {s.vx[0] - vt, s.omega[0], c.dt};
}

std::vector<AnalyticResult> oblique_sliding_case(const CaseRun& run) {
  constexpr double kVt = 1.0, kMu = 0.1, kVn = 1.0;
  const Oblique got = run_oblique(kVt, kMu, run);
  const ClippedImpact impact(0.5, kMass, kVn);
  const double impulse = kMass * (1.0 + impact.e) * kVn;
  const double domega = -kMu / kInertia * (kR * impulse - 0.5 * impact.load_times_overlap());
  const std::string of = ", e_clip = " + format_double(impact.e, "%.6f") + " (e = 0.5), mu = 0.1, vt = 1 m/s, vn = 1 m/s";
  return {result("oblique impact sliding", "oblique sliding tangential velocity change", "dv_t = -mu (1 + e_clip) |v_n|" + of,
                 run, got.dt, -kMu * (1.0 + impact.e) * kVn, got.dvt, shaped_order(run)),
          result("oblique impact sliding", "oblique sliding spin change",
                 "d omega = -(mu/I) int fn (r - delta/2) dt = -(mu/I)(r m (1+e_clip)|v_n| - int fn delta dt/2)" + of,
                 run, got.dt, domega, got.domega, shaped_order(run))};
}

// Below Δt/Δt_c ~ 0.01 the lag's first-order error dominates; above it, the switches from stick to slip and the
// contact's end fall between steps at places that change with Δt, and the errors scatter (~1e-3 up to 0.1).
const char* const kStickNote = "first order below dt/dt_c ~ 0.01; above, where the stick-slip switches and the contact's "
                               "end fall between steps varies with dt and the errors scatter";

std::vector<AnalyticResult> oblique_sticking_case(const CaseRun& run) {
  constexpr double kVt = 0.2, kMu = 0.5, kVn = 1.0;
  const Oblique got = run_oblique(kVt, kMu, run);
  const ObliqueOutcome ref = oblique_impact_reference(kR, kVt, kVn, 0.5, kMu, 1 << 16);
  const std::string of = "reference (no closed form): the model's continuous-time contact, normal motion exact, "
                         "tangential law at t_c/2^17 extrapolated; e = 0.5, mu = 0.5, vt = 0.2 m/s, vn = 1 m/s";
  const std::string note = run.scheme == VelocityScheme::lagged ? kStickNote : "";
  return {result("oblique impact sticking", "oblique sticking tangential velocity change",
                 "dv_t " + of + " (rigid sticking would give -vt/3)", run, got.dt, ref.dvt, got.dvt, shaped_order(run), note),
          result("oblique impact sticking", "oblique sticking spin change", "d omega " + of, run, got.dt, ref.domega,
                 got.domega, shaped_order(run), note)};
}

// --- a static stack: 10 disks on a floor -----------------------------------------------------------------------
//
// At rest the contact k from the bottom carries the 11 - k disks above it: overlap (11 - k) m g / kn (floor and
// pairs share kn). Equilibrium is a state of constant forces, exact at any Δt; global damping (3e4 N s/m, the
// stack's slowest mode overdamped with a rate of ~8/s) brings the stack there by 4 s, down to a floor set by
// rounding: once a disk's step v Δt is below half an ulp of its height its position stops changing, the
// damping force C v that is left is carried by the springs, and the overlaps stay off by C ulp(y)/(2 Δt kn):
// 2e-11 of the top overlap at Δt/Δt_c = 0.01 (y = 5.7 m), growing as 1/Δt. (Measured: the state is frozen
// from 4 s on, with |v| = 4.5e-12 m/s.)

std::vector<AnalyticResult> static_stack_case(const CaseRun& run) {
  constexpr int kN = 10;
  std::string list;
  for (int k = 0; k < kN; ++k) {
    list += std::string(k ? ", " : "") + R"({"position": [0, )" + format_exact(kR + 1e-6 + k * (2.0 * kR + 1e-6)) +
            R"(], "radius": 0.3})";
  }
  const std::string json = R"({"gravity": [0, -9.81], "particles": {"list": [)" + list + R"(]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 10}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.05}},
    "damping": {"translational": 3e4, "rotational": 0},
    )" + std::string(kTimeJson) + "}";
  const CaseScene c = case_scene(json, run);
  auto sim = start(c);
  while (sim->time() < 4.0 - 1e-9) sim->step();
  const ParticleState& s = sim->state();
  const auto overlap = [&](int k) {  // contact k from the bottom, 1 = the floor
    const auto i = static_cast<std::size_t>(k - 1);
    return k == 1 ? kR - s.y[0] : 2.0 * kR - (s.y[i] - s.y[i - 1]);
  };
  const auto expected = [&](int k) { return (kN + 1 - k) * kMass * kG / kKn; };
  int worst = 1;
  for (int k = 2; k <= kN; ++k) {
    const auto err = [&](int j) { return std::abs(overlap(j) - expected(j)) / expected(j); };
    if (err(k) > err(worst)) worst = k;
  }
  const std::string form = "delta_k = (disks above contact k) m g / kn";
  const std::string note = "no dt error (an equilibrium); the floor is where a step moves a position by less than half an "
                           "ulp and the damping stops acting, C ulp(y)/(2 dt kn): it grows as 1/dt";
  return {result("static stack", "stack overlap, floor contact (10 disks above)", form, run, c.dt, expected(1), overlap(1), 0, note),
          result("static stack", "stack overlap, top contact (1 disk above)", form, run, c.dt, expected(kN), overlap(kN), 0, note),
          result("static stack", "stack overlap, worst of the 10 contacts", form + " (the contact furthest off)", run, c.dt,
                 expected(worst), overlap(worst), 0, note)};
}

// --- water drag alone: two disks approaching across a water film, not touching --------------------------------
//
// Only the normal drag acts (paper eqs. 3-4): m_eff v' = -k v², k = CD a ρw / 2, a = 2r, hence
// 1/v = 1/v0 + (k / m_eff) t. The measured slope is the least-squares slope of 1/v over 0 .. 0.5 s (where the
// gap falls from 0.6 to ~0.2 m). Under the lagged scheme the drag takes the last half step's velocity, so the
// step is explicit Euler for v' = -c v² and 1/v grows by c Δt (1 + c v Δt + ...) per step: a first-order error
// of c v Δt. Out of contact the semi-implicit scheme takes the velocity half a step on at the last step's
// acceleration, v + (v - v_before)/2: the second-order Adams-Bashforth step.

std::vector<AnalyticResult> drag_case(const CaseRun& run) {
  const std::string json = R"({"gravity": [0, 0],
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "velocity": [0.5, 0]},
                           {"position": [1.2, 0], "radius": 0.3, "velocity": [-0.5, 0]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3}},
    "water": {"density": 1500, "gap": 1.0, "drag_coefficients": [{"below_radius": 0.5, "cd": 0.70}, {"cd": 0.80}]},
    )" + std::string(kTimeJson) + "}";
  const CaseScene c = case_scene(json, run);
  auto sim = start(c);
  const ParticleState& s = sim->state();
  std::vector<double> t{0.0}, inverse{1.0 / (s.vx[0] - s.vx[1])};
  while (sim->time() < 0.5 - 1e-9) {
    sim->step();
    t.push_back(sim->time());
    inverse.push_back(1.0 / (s.vx[0] - s.vx[1]));
  }
  const double slope = 0.70 * (2.0 * kR) * 1500.0 / (2.0 * (kMass / 2.0));
  return {result("drag decay", "drag decay slope of 1/v",
                 "d(1/v)/dt = CD (2r) rho_w / (2 m_eff), CD = 0.70, rho_w = 1500 kg/m^3, m_eff = m/2", run, c.dt, slope,
                 fit_line(t, inverse).slope, shaped_order(run))};
}

using CaseRunner = std::function<std::vector<AnalyticResult>(const CaseRun&)>;

const std::vector<std::pair<std::string, CaseRunner>>& cases() {
  static const std::vector<std::pair<std::string, CaseRunner>> all = {
      {"restitution e=0.1", [](const CaseRun& r) { return restitution_case(0.1, r); }},
      {"restitution e=0.5", [](const CaseRun& r) { return restitution_case(0.5, r); }},
      {"restitution e=0.9", [](const CaseRun& r) { return restitution_case(0.9, r); }},
      {"incline rolling", [](const CaseRun& r) { return incline_rolling_case(0.0, r); }},
      {"incline sliding", [](const CaseRun& r) { return incline_sliding_case(0.0, r); }},
      {"slide-to-roll", slide_to_roll_case},
      {"oblique impact sticking", oblique_sticking_case},
      {"oblique impact sliding", oblique_sliding_case},
      {"static stack", static_stack_case},
      {"drag decay", drag_case},
      {"incline rolling 10 km", [](const CaseRun& r) { return incline_rolling_case(1.0e4, r); }},
      {"incline sliding 10 km", [](const CaseRun& r) { return incline_sliding_case(1.0e4, r); }},
  };
  return all;
}

}  // namespace

ObliqueOutcome oblique_impact_reference(double r, double vt, double vn, double restitution, double mu, int steps) {
  const double m = kDensity * M_PI * r * r, inertia = 0.5 * m * r * r;
  const ClippedImpact impact(restitution, m, vn);
  const ContactLaw law{kKn, kKs, mu};
  const auto run = [&](int n) {
    ContactState c;
    c.eta_n = impact.eta;
    c.eta_s = dashpot_for_damping_ratio(impact.zeta, m, kKs);
    const double h = impact.t_c / n;
    double vx = vt, w = 0.0;
    for (int k = 0; k < n; ++k) {
      const double t = (k + 0.5) * h, overlap = impact.overlap(t), lever = r - 0.5 * overlap;
      // As the step computes a floor contact: n = (0, -1), t = (1, 0), vs = -vx - ω L, the disk gets -fs along x
      // and the torque -fs L.
      const double vs = -vx - w * lever;
      const ContactForce f = spring_dashpot_coulomb(law, c, overlap, {-impact.overlap_rate(t), vs, -impact.overlap_rate(t), vs, vs * h});
      vx -= h * f.fs / m;
      w -= h * f.fs * lever / inertia;
    }
    return ObliqueOutcome{vx - vt, w};
  };
  const ObliqueOutcome coarse = run(steps), fine = run(2 * steps);
  return {2.0 * fine.dvt - coarse.dvt, 2.0 * fine.domega - coarse.domega};
}

std::vector<std::string> analytic_case_names() {
  std::vector<std::string> names;
  for (const auto& c : cases()) names.push_back(c.first);
  return names;
}

std::string scheme_name(VelocityScheme scheme) { return scheme == VelocityScheme::semi_implicit ? "semi_implicit" : "lagged"; }

std::vector<AnalyticResult> run_analytic_case(const std::string& name, double dt_ratio, VelocityScheme scheme) {
  if (!(dt_ratio > 0.0 && dt_ratio <= 1.0)) {
    throw std::invalid_argument("analytic case '" + name + "': dt/dt_c must be in (0, 1], found " + format_number(dt_ratio));
  }
  for (const auto& [case_name, run] : cases()) {
    if (case_name != name) continue;
    const auto begin = std::chrono::steady_clock::now();
    std::vector<AnalyticResult> out = run(CaseRun{dt_ratio, scheme});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    for (AnalyticResult& r : out) r.wall_s = wall;
    return out;
  }
  std::string known;
  for (const std::string& n : analytic_case_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("no analytic case '" + name + "' (the cases: " + known + ")");
}

std::vector<AnalyticResult> run_analytic_suite(const std::vector<double>& ratios, VelocityScheme scheme) {
  std::vector<AnalyticResult> out;
  for (const std::string& name : analytic_case_names()) {
    for (const double ratio : ratios) {
      std::vector<AnalyticResult> some = run_analytic_case(name, ratio, scheme);
      out.insert(out.end(), some.begin(), some.end());
    }
  }
  return out;
}

std::vector<AnalyticResult> run_analytic_at(double dt_ratio, VelocityScheme scheme) {
  return run_analytic_suite({dt_ratio}, scheme);
}

std::vector<ObservedOrder> observed_orders(const std::vector<AnalyticResult>& results) {
  std::vector<ObservedOrder> out;
  std::vector<std::vector<double>> xs, ys;
  for (const AnalyticResult& r : results) {
    std::size_t k = 0;
    while (k < out.size() && !(out[k].quantity == r.quantity && out[k].scheme == r.scheme)) ++k;
    if (k == out.size()) {
      out.push_back({r.scheme, r.quantity, r.expected_order, kNaN, 0, 0, r.order_note});
      xs.emplace_back();
      ys.emplace_back();
    }
    if (std::isfinite(r.error) && r.error >= kRoundingLevel && r.dt > 0.0) {
      xs[k].push_back(std::log(r.dt));
      ys[k].push_back(std::log(r.error));
    } else {
      ++out[k].rounding;
    }
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].points = xs[k].size();
    if (out[k].points >= 2) out[k].order = fit_line(xs[k], ys[k]).slope;
  }
  return out;
}

}  // namespace debrisbox
