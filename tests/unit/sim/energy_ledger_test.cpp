// The energy ledger (sim/energy_ledger.h) closes: on each case below the residual (what the ledger does not
// explain) is within the bookkeeping error the ledger's own rules predict, and shrinks with Δt at the
// integrator's order.
//
// Where the tolerances come from. Gravity and global damping are counted with the mid-step velocity, exactly
// as the leapfrog applies them: they close with the kinetic energy to rounding (1e-12 relative). A dashpot
// (and a slip, and the drag) is counted with the velocity its force was computed from, while the kinetic energy
// changes by f . (v(t - dt/2) + v(t + dt/2)) / 2 dt. Under the lagged scheme that velocity is v(t - dt/2), and
// over one contact of a head-on pair the difference sums to eta dt / 4 (vn_in^2 - vn_out^2) (a telescoping sum),
// which is zeta w0 dt of the energy the dashpot dissipated (w0 = sqrt(kn / m_eff), eta = 2 zeta sqrt(m_eff kn)): a
// first-order term, positive (the ledger overstates what a decelerating dashpot took). Under the semi-implicit
// scheme (the default) it is the mean of v(t - dt/2) and v(t + dt/2) as the contact's own spring-dashpot makes them,
// which for a lone pair is the leapfrog's mean exactly: the residual is second order, the springs' own error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "model/contact_law.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"

namespace debrisbox {
namespace {

std::unique_ptr<Simulation> make(const std::string& json) {
  const Scene scene = load_scene_text(json, "ledger_test.json");
  auto sim = make_simulation(scene, initial_state(scene));
  sim->begin_ledger();
  return sim;
}

double kinetic(const Simulation& sim) { return sim.measure_energy().kinetic; }
double elastic(const Simulation& sim) { return sim.measure_contacts().elastic_energy; }
double residual(const Simulation& sim) { return sim.ledger().residual(kinetic(sim), elastic(sim)); }

constexpr double kRadius = 0.3, kDensity = 2500.0, kKn = 9e6;
const double kMass = kDensity * M_PI * kRadius * kRadius;

// A head-on pair at 1 m/s relative speed, without gravity; steps until they are apart again.
std::unique_ptr<Simulation> collided_pair(const char* damping, double dt, const char* scheme = "semi_implicit") {
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "gravity": [0, 0], "integration": {"scheme": "%s"},
    "particles": {"list": [
      {"position": [0, 0], "radius": %g, "velocity": [0.5, 0]},
      {"position": [0.61, 0], "radius": %g, "velocity": [-0.5, 0]}]},
    "contact": {"particle_particle": {"kn": %g, "ks": 3e6, "mu": 0.1, %s}},
    "time": {"dt": %g, "end": 1, "output_interval": 0.01}})",
                scheme, kRadius, kRadius, kKn, damping, dt);
  auto sim = make(json);
  const ParticleState& s = sim->state();
  while (!(s.vx[1] - s.vx[0] > 0.0 && s.x[1] - s.x[0] > 2 * kRadius + 0.005)) sim->step();
  return sim;
}

TEST(EnergyLedger, RestitutionPairClosesWithinTheLaggedDashpotsBookkeepingTerm) {
  const double e = 0.5, dt = 1e-5;
  const double zeta = damping_ratio_from_restitution(e), w0 = std::sqrt(kKn / (kMass / 2));
  auto sim = collided_pair(R"("restitution": 0.5)", dt, "lagged");
  const EnergyLedger l = sim->ledger();
  const double v_out = sim->state().vx[1] - sim->state().vx[0];
  const double m_eff = kMass / 2, v_in = 1.0;
  EXPECT_DOUBLE_EQ(l.start, 0.5 * m_eff * v_in * v_in);
  // The dashpot took what the pair lost (the spring holds nothing once apart).
  const double lost = 0.5 * m_eff * (v_in * v_in - v_out * v_out);
  const double predicted = 0.25 * (2 * zeta * std::sqrt(m_eff * kKn)) * dt * (v_in * v_in - v_out * v_out);
  std::printf("restitution pair: lost %.6g, normal dashpot %.6g, residual %.6g, predicted %.6g\n", lost,
              l.normal_damping, residual(*sim), predicted);
  EXPECT_NEAR(l.normal_damping, lost, 1.5 * predicted);
  // The spring's own (second-order) error is what is left: 5e-7 of the energy on the elastic pair at this dt,
  // 0.2 % of the predicted term.
  EXPECT_NEAR(residual(*sim), predicted, 0.02 * predicted);
  EXPECT_LT(residual(*sim) / l.work_done(), zeta * w0 * dt);
}

TEST(EnergyLedger, RestitutionPairClosesToSecondOrderUnderTheSemiImplicitScheme) {
  // The lagged scheme's first-order term, zeta w0 dt of the work (5.4e-4 here), is gone: what is left is below
  // (w0 dt)^2 of the work (2.5e-6; measured 1.9e-6), as for the springs alone.
  const double dt = 1e-5, w0 = std::sqrt(kKn / (kMass / 2));
  auto sim = collided_pair(R"("restitution": 0.5)", dt);
  const double v_out = sim->state().vx[1] - sim->state().vx[0], m_eff = kMass / 2;
  const double lost = 0.5 * m_eff * (1.0 - v_out * v_out);
  const EnergyLedger l = sim->ledger();
  std::printf("restitution pair, semi-implicit: lost %.6g, normal dashpot %.6g, residual %.3g of the work\n", lost,
              l.normal_damping, residual(*sim) / l.work_done());
  EXPECT_LT(std::abs(residual(*sim)) / l.work_done(), (w0 * dt) * (w0 * dt));
  EXPECT_NEAR(l.normal_damping, lost, (w0 * dt) * (w0 * dt) * lost);
}

// The observed order: the least-squares slope of log |residual| against log dt over dt, dt/2, dt/4, dt/8.
double observed_order(const char* damping, const char* scheme = "semi_implicit") {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (double dt : {4e-5, 2e-5, 1e-5, 5e-6}) {
    auto sim = collided_pair(damping, dt, scheme);
    const double x = std::log(dt), y = std::log(std::abs(residual(*sim)) / sim->ledger().work_done());
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(EnergyLedger, ElasticPairResidualShrinksAsDtSquared) {
  // No dashpot: only the spring's integration error is left, second order; its size at each dt depends on
  // where in a step the contact begins and ends, so the slope is taken over four halvings (measured 1.8).
  const double order = observed_order(R"("eta_n": 0, "eta_s": 0)");
  std::printf("elastic pair: observed order %.2f\n", order);
  EXPECT_GT(order, 1.5);
  EXPECT_LT(order, 2.5);
}

TEST(EnergyLedger, DampedPairResidualShrinksAsDtUnderTheLaggedScheme) {
  // The dashpot's bookkeeping term zeta w0 dt dominates: first order, as the lagged dashpot itself.
  const double order = observed_order(R"("restitution": 0.5)", "lagged");
  std::printf("damped pair, lagged: observed order %.2f\n", order);
  EXPECT_NEAR(order, 1.0, 0.05);
}

TEST(EnergyLedger, DampedPairResidualShrinksAsDtSquaredUnderTheSemiImplicitScheme) {
  const double order = observed_order(R"("restitution": 0.5)");
  std::printf("damped pair, semi-implicit: observed order %.2f\n", order);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.2);
}

TEST(EnergyLedger, GlobalDampingAndGravityCloseToRounding) {
  // A spinning disk falling through air with global damping and no contact: both terms are counted as the
  // leapfrog applies them, so the ledger closes to rounding.
  auto sim = make(R"({
    "gravity": [0, -9.81],
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "velocity": [3, 1], "angular_velocity": 5}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "restitution": 0.5}},
    "damping": {"translational": 300, "rotational": 30},
    "time": {"dt": 1e-3, "end": 10, "output_interval": 0.1}})");
  for (int k = 0; k < 2000; ++k) sim->step();
  const EnergyLedger l = sim->ledger();
  EXPECT_GT(l.global_damping, 0.1 * l.work_done());
  EXPECT_LT(std::abs(residual(*sim)), 1e-12 * l.work_done());
}

TEST(EnergyLedger, SlideToRollFrictionTakesWhatTheClosedFormSays) {
  // A disk sliding on a floor at v0 without spin, resting on its static overlap d = m g / kn: friction slows
  // and spins it until it rolls. Angular momentum about the contact point is conserved, with the model's
  // lever l = r - d/2: v_f = v0 / (1 + I / (m l^2)), and the friction took 1/2 m v0^2 - 1/2 m v_f^2 - 1/2 I
  // (v_f / l)^2 (1/3 of the kinetic energy for a point contact).
  const double g = 9.81, kn = 9e6, v0 = 2.0;
  const double d = kMass * g / kn, l = kRadius - 0.5 * d, inertia = 0.5 * kMass * kRadius * kRadius;
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "gravity": [0, -9.81],
    "particles": {"list": [{"position": [0, %.17g], "radius": 0.3, "velocity": [%g, 0]}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-10, 0], [40, 0]], "solid_side": "right"}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.5},
                "particle_wall": {"kn": %g, "ks": 3e6, "mu": 0.3, "restitution": 0.5}},
    "time": {"dt": 1e-5, "end": 10, "output_interval": 0.1}})",
                kRadius - d, v0, kn);
  auto sim = make(json);
  const double t_roll = v0 / (3 * 0.3 * g);
  while (sim->time() < 2 * t_roll) sim->step();
  const double vf = v0 / (1 + inertia / (kMass * l * l));
  const double taken = 0.5 * kMass * v0 * v0 - 0.5 * kMass * vf * vf - 0.5 * inertia * (vf / l) * (vf / l);
  const EnergyLedger L = sim->ledger();
  std::printf("slide to roll: friction %.6g closed form %.6g residual %.3g of %.6g\n", L.friction, taken,
              residual(*sim), L.work_done());
  EXPECT_NEAR(sim->state().vx[0], vf, 1e-3 * vf);
  // At the switch to rolling the tangential spring holds up to (mu m g)^2 / (2 ks) (0.72 J here, 1.5e-3 of
  // the energy taken), which the tangential dashpot then takes only partly; 1e-4 for v_f's own tolerance.
  const double spring = std::pow(0.3 * kMass * g, 2) / (2 * 3e6);
  EXPECT_NEAR(L.friction + L.tangential_damping, taken, spring + 1e-4 * taken);
  EXPECT_LT(std::abs(residual(*sim)), 2e-3 * L.work_done());
}

TEST(EnergyLedger, DragDecayIsWhatThePairLost) {
  // Two disks approaching across a water film, never touching: the drag took all the kinetic energy lost.
  // Counted with the half-step-behind speed, it overstates by k v dt / (2 m_eff) of itself at most.
  auto sim = make(R"({
    "gravity": [0, 0],
    "particles": {"list": [
      {"position": [0, 0], "radius": 0.3, "velocity": [0.5, 0]},
      {"position": [1.2, 0], "radius": 0.3, "velocity": [-0.5, 0]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3}},
    "water": {"density": 1500, "gap": 1.0, "drag_coefficients": [{"cd": 0.70}]},
    "time": {"dt": 1e-4, "end": 1, "output_interval": 0.01}})");
  for (int k = 0; k < 5000; ++k) sim->step();
  ASSERT_GT(sim->state().x[1] - sim->state().x[0], 0.6);
  const EnergyLedger l = sim->ledger();
  const double k_drag = 0.70 * 0.6 * 1500 / 2, m_eff = kMass / 2, v0 = 1.0, dt = 1e-4;
  const double lost = l.start - kinetic(*sim);
  std::printf("drag: took %.9g lost %.9g residual %.3g bound %.3g\n", l.drag, lost, residual(*sim),
              k_drag * v0 * dt / (2 * m_eff) * l.drag);
  EXPECT_GT(lost, 0.3 * l.start);
  EXPECT_GE(residual(*sim), 0.0);
  EXPECT_LE(residual(*sim), k_drag * v0 * dt / (2 * m_eff) * l.drag);
}

TEST(EnergyLedger, SettlingPileClosesWithinTheDashpotBound) {
  // 150 disks dropped into a box settle with dashpots, friction and many contacts at once. Every dissipative
  // term is counted with the lagged velocity; the leading bookkeeping term of each contact is zeta w dt of
  // what its dashpot took (w = sqrt(kn / m_eff) <= sqrt(2 kn / m_min)): the residual must stay below that
  // bound applied to all the dissipation.
  auto sim = make(R"({
    "gravity": [0, -9.81],
    "particles": {"generator": {"region": {"min": [0.5, 0.5], "max": [9.5, 12]}, "count": 150,
      "median_radius": 0.3, "sigma": 0.2, "min_radius": 0.2, "max_radius": 0.45, "seed": 3}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 20], [0, 0], [10, 0], [10, 20]], "solid_side": "right"}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.5},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 10, "output_interval": 0.1}})");
  for (int k = 0; k < 30000; ++k) sim->step();
  const EnergyLedger l = sim->ledger();
  const double m_min = kDensity * M_PI * 0.2 * 0.2;
  const double bound = damping_ratio_from_restitution(0.5) * std::sqrt(2 * 9e6 / m_min) * 1e-4 * l.dissipated();
  std::printf("pile: dissipated %.6g of %.6g, kinetic %.3g, residual %.3g (%.3g of the work), bound %.3g\n",
              l.dissipated(), l.work_done(), kinetic(*sim), residual(*sim), residual(*sim) / l.work_done(), bound);
  EXPECT_GT(l.dissipated(), 0.5 * l.work_done());  // it did settle
  EXPECT_LT(std::abs(residual(*sim)), bound);
}

// The frictional pile of the test above, 2 s of its fall and first impacts at dt, dt/2 and dt/4: the residual as
// a fraction of the work, and the observed order (least-squares slope of its log against log dt).
double frictional_pile_order(const char* scheme) {
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "gravity": [0, -9.81], "integration": {"scheme": "%s"},
    "particles": {"generator": {"region": {"min": [0.5, 0.5], "max": [9.5, 12]}, "count": 150,
      "median_radius": 0.3, "sigma": 0.2, "min_radius": 0.2, "max_radius": 0.45, "seed": 3}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 20], [0, 0], [10, 0], [10, 20]], "solid_side": "right"}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.5},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 10, "output_interval": 0.1}})",
                scheme);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (double dt : {2e-4, 1e-4, 5e-5}) {
    Scene scene = load_scene_text(json, "ledger_test.json");
    scene.time.dt = dt;
    auto sim = make_simulation(scene, initial_state(scene));
    sim->begin_ledger();
    while (sim->time() < 2.0) sim->step();
    const double f = residual(*sim) / sim->ledger().work_done();
    std::printf("frictional pile, %s, dt %g: residual %.3g of the work\n", scheme, dt, f);
    const double x = std::log(dt), y = std::log(std::abs(f));
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(EnergyLedger, FrictionalPileResidualShrinksAsDtSquaredUnderTheSemiImplicitScheme) {
  // Where contacts stick and slip by turns from one step to the next, the velocity a term was computed from is off
  // by the change of the other forces within the step at every turn: booked at it, the tangential force's work has
  // a first-order error (measured 1.15 here before this scheme booked it over each step's interval; the lagged
  // scheme's ledger, off by its dashpots' lag too, 1.01). Booked as the kicks applied it, what is left is second
  // order (measured 2.06; the pile is chaotic, so the three runs differ, hence 1.8).
  const double order = frictional_pile_order("semi_implicit");
  std::printf("frictional pile, semi-implicit: observed order %.2f\n", order);
  EXPECT_GT(order, 1.8);
}

}  // namespace
}  // namespace debrisbox
