// The analytic part of `debrisbox verify`: tiny scenes whose outcome has a closed form, each run at a given
// Δt/Δt_c under a given velocity scheme (scene/scene.h, VelocityScheme), measured, and compared. Δt_c is the
// scene's critical step (sim/model_terms.h step_limit), 2 sqrt(m/kn)(sqrt(1 + ζ²) - ζ), the same for both
// schemes: they are compared at the same Δt, hence at the same cost.
//
// What the step should do to each quantity, and so which order of convergence to expect:
//   - Leapfrog (central differences) is second order for forces that depend on positions only.
//   - The normal and tangential dashpots, the Coulomb slip and the water drag take the velocity at the step.
//     Under the lagged scheme that is v(t - Δt/2), a first-order lag: to leading order it acts as a contact
//     stiffer and more damped by the factor 1/(1 - ζ ω0 Δt) (m δ'' = -fn with fn = kn δ + η δ'(t - Δt/2)),
//     so every quantity that a dashpot or the drag shapes (restitution, contact duration, the impulses of an
//     impact, the drag decay) converges at first order. The semi-implicit scheme takes each contact's own
//     spring-dashpot at the mean velocity over the step (model/contact_law.h, semi_implicit_velocity), which is
//     second order, and so are those quantities.
//   - A phase in which every force is constant (a disk rolling or sliding down an incline, sliding on a floor,
//     resting in a stack) is integrated exactly by the leapfrog at any Δt: its closed form is met to rounding,
//     and no order of convergence exists to observe (expected_order 0).
// Every case uses the paper's springs (kn 9e6, ks 3e6 N/m) and disks of r = 0.3 m, ρs = 2500 kg/m³, so
// Δt_c is 1e-2 .. 1.8e-2 s and one case costs milliseconds at Δt/Δt_c = 0.01.
//
// Times are read as the program reports them: the state after a step is the state at Simulation::time(),
// velocities included (the leapfrog's v(t - Δt/2), as series.csv writes it).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace debrisbox {

// One measured quantity of one case at one Δt/Δt_c.
struct AnalyticResult {
  std::string scheme;       // "semi_implicit" or "lagged" (scheme_name)
  std::string case_name;    // e.g. "restitution e=0.5"
  std::string quantity;     // e.g. "contact duration e=0.5"; unique across the suite
  std::string closed_form;  // the formula the expected value comes from, as text
  double dt_ratio = 0.0;    // Δt / Δt_c
  double dt = 0.0;          // s
  double expected = 0.0;    // the closed form's value (unit of the quantity)
  double measured = 0.0;    // the simulation's value
  double error = 0.0;       // |measured - expected| / |expected|
  double wall_s = 0.0;      // s of wall time for the whole case (every quantity of a run shares it)
  int expected_order = 0;   // order of the Δt error as Δt -> 0: 1, 2, or 0 when the scheme makes none
  std::string order_note;   // what the errors do across kVerifyRatios when that is more than expected_order says
};

// The ratios: Δt/Δt_c = 0.01 .. 0.2 (0.2 is the largest step a lagged scene may use), with the paper's own,
// 0.053 (Δt = 2.5e-4 s on its lightest disk against the wall law of e = 0.05).
inline constexpr double kVerifyRatios[] = {0.01, 0.02, 0.053, 0.1, 0.2};
inline constexpr double kPaperRatio = 0.053;

std::string scheme_name(VelocityScheme scheme);

// Errors below this are rounding, not a Δt error: left out of the order fits. The coarsest single measurement
// here is an overlap of ~7e-4 m taken from positions 1e4 m from the origin, whose double spacing is 1.8e-12 m:
// a relative resolution of ~3e-9, which the incline's fit over 10^4 steps averages down (measured: <= 3e-12).
// The static stack's floor is 2e-11 (see the case). Every Δt error of a first-order quantity is above 1e-5.
inline constexpr double kRoundingLevel = 1e-9;

// The cases, in the order the suite runs them.
std::vector<std::string> analytic_case_names();

// Runs one case at Δt = dt_ratio Δt_c. std::invalid_argument for an unknown name or a ratio outside (0, 1]
// (above 1 a single contact is unstable).
std::vector<AnalyticResult> run_analytic_case(const std::string& name, double dt_ratio,
                                              VelocityScheme scheme = VelocityScheme::semi_implicit);

// Every case at every ratio: case by case, each at the ratios in the order given.
std::vector<AnalyticResult> run_analytic_suite(const std::vector<double>& ratios,
                                               VelocityScheme scheme = VelocityScheme::semi_implicit);

// Every case at one ratio (what `debrisbox check` prints for a scene's Δt/Δt_c). Its cost grows as
// 1/dt_ratio: about 0.1 s of wall time at 0.01.
std::vector<AnalyticResult> run_analytic_at(double dt_ratio, VelocityScheme scheme = VelocityScheme::semi_implicit);

// The observed order of one quantity: the least-squares slope of log(error) against log(Δt) over its
// results whose error is finite and at least kRoundingLevel.
struct ObservedOrder {
  std::string scheme;
  std::string quantity;
  int expected_order = 0;
  double order = 0.0;        // NaN with fewer than two points used
  std::size_t points = 0;    // results fitted
  std::size_t rounding = 0;  // results left out: error below kRoundingLevel (or not finite)
  std::string note;          // the quantity's order_note
};

// One per quantity and scheme, in the order they first appear in `results`.
std::vector<ObservedOrder> observed_orders(const std::vector<AnalyticResult>& results);

// The continuous-time reference of an oblique impact of a disk on a flat wall, for the sticking branch,
// which has no closed form: the normal motion is the clipped spring-dashpot oscillator in closed form and
// the tangential motion is the contact law (model/contact_law.h) stepped with Δt = t_c / steps, then
// Richardson-extrapolated from `steps` and 2 `steps` (its own lag is first order). The disk (radius r,
// density 2500) arrives with tangential velocity vt and normal speed vn > 0, no spin, at a wall class with
// the given restitution (the dashpots 2 ζ sqrt(m k)), Kn 9e6, Ks 3e6 and friction mu.
struct ObliqueOutcome {
  double dvt = 0.0;     // m/s, change of the centre's tangential velocity (along vt)
  double domega = 0.0;  // rad/s, counter-clockwise, the wall below the disk and vt > 0 along +x
};
ObliqueOutcome oblique_impact_reference(double r, double vt, double vn, double restitution, double mu, int steps);

}  // namespace debrisbox
