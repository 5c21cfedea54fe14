// The analytic part of `debrisbox verify` (src/app/verify/analytic/analytic_cases.h): each quantity against its closed form
// at Δt/Δt_c = 0.01, its observed order of convergence over 0.01 .. 0.2, and the files of the report.
//
// Where the bounds come from. The step is leapfrog, second order for position-dependent forces, but the
// dashpots, the Coulomb slip and the drag take v(t - Δt/2) at time t. For a contact that lag is, to leading
// order, the same contact made stiffer and more damped: m δ'' = -fn with fn = kn δ + η δ'(t - Δt/2)
// = kn δ + η δ' + η Δt fn / (2 m), i.e. fn = (kn δ + η δ') / (1 - c), c = ζ ω0 Δt. lag_model() below evaluates
// the closed forms of that modified contact (ζ' = ζ / sqrt(1 - c), kn' = kn / (1 - c)); its difference from the
// exact closed form is the first-order error the simulation should show. Next to it come second-order terms:
// the leapfrog's frequency error (ω0 Δt)²/24 and the truncation where the force falls to zero inside a step,
// which costs at most |dfn/dt| Δt²/8 of impulse, (ω0 Δt)²/8 relative for a light dashpot. So a bound
// lag (1 + 10 %) + (ω0 Δt)²/6: the 10 % for the lag model's own next term, c <= 1 % at 0.01.
// The lag-model numbers were computed before the cases first ran; the sticking branch (no lag model) and the
// rounding bound were derived after a first look at their errors. The measured values are in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/verify/analytic/analytic_cases.h"
#include "app/verify/analytic/analytic_report.h"
#include "common/format.h"
#include "io/atomic_file.h"
#include "model/contact_law.h"
#include "unit/support/temp_dir.h"
#include "version.h"

namespace debrisbox {
namespace {

constexpr double kR = 0.3, kKn = 9e6;
const double kMass = 2500.0 * M_PI * kR * kR;
const double kInertia = 0.5 * kMass * kR * kR;

const std::vector<double>& ratios() {
  static const std::vector<double> r(std::begin(kVerifyRatios), std::end(kVerifyRatios));
  return r;
}

// The suite at the five ratios under each scheme, once per test process (~0.6 s each).
const std::vector<AnalyticResult>& lagged_suite() {
  static const std::vector<AnalyticResult> results = run_analytic_suite(ratios(), VelocityScheme::lagged);
  return results;
}
const std::vector<AnalyticResult>& semi_suite() {
  static const std::vector<AnalyticResult> results = run_analytic_suite(ratios(), VelocityScheme::semi_implicit);
  return results;
}
const std::vector<AnalyticResult>& suite(VelocityScheme scheme) {
  return scheme == VelocityScheme::lagged ? lagged_suite() : semi_suite();
}

const AnalyticResult& at(const std::vector<AnalyticResult>& results, const std::string& quantity, double ratio) {
  for (const AnalyticResult& r : results) {
    if (r.quantity == quantity && r.dt_ratio == ratio) return r;
  }
  ADD_FAILURE() << "no result for '" << quantity << "' at " << ratio;
  static const AnalyticResult none{};
  return none;
}

double order_of(const std::vector<AnalyticResult>& results, const std::string& quantity) {
  for (const ObservedOrder& o : observed_orders(results)) {
    if (o.quantity == quantity) return o.order;
  }
  ADD_FAILURE() << "no order for '" << quantity << "'";
  return NAN;
}

// The clipped spring-dashpot impact, written out again here (not the library's): restitution, duration and
// ∫ fn δ dt, the last by Simpson's rule on the closed-form δ(t) (the library integrates it analytically).
struct Clipped {
  double e, t_c, load_overlap;
};
Clipped clipped(double zeta, double kn, double m, double v) {
  const double w0 = std::sqrt(kn / m), a = zeta * w0, wd = w0 * std::sqrt(1 - zeta * zeta), b = zeta / std::sqrt(1 - zeta * zeta);
  const double phi = M_PI - std::atan2(2 * zeta * std::sqrt(1 - zeta * zeta), 1 - 2 * zeta * zeta);
  const double t_c = phi / wd, eta = 2 * zeta * std::sqrt(m * kn);
  const auto f = [&](double t) {
    const double d = v / wd * std::exp(-a * t) * std::sin(wd * t);
    const double rate = v * std::exp(-a * t) * (std::cos(wd * t) - a / wd * std::sin(wd * t));
    return (kn * d + eta * rate) * d;
  };
  const int n = 20000;  // even
  double sum = f(0) + f(t_c);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * f(t_c * k / n);
  return {std::exp(-b * phi) * (b * std::sin(phi) - std::cos(phi)), t_c, sum * t_c / (3 * n)};
}

// The closed forms of the contact as the lagged dashpot makes it, to first order in c = ζ ω0 Δt.
Clipped lag_model(double zeta, double m, double v, double dt) {
  const double c = zeta * std::sqrt(kKn / m) * dt;
  return clipped(zeta / std::sqrt(1 - c), kKn / (1 - c), m, v);
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

// --- the suite runs -------------------------------------------------------------------------------------------

class AnalyticSuiteScheme : public testing::TestWithParam<VelocityScheme> {};
INSTANTIATE_TEST_SUITE_P(Schemes, AnalyticSuiteScheme, testing::Values(VelocityScheme::semi_implicit, VelocityScheme::lagged),
                         [](const testing::TestParamInfo<VelocityScheme>& p) { return scheme_name(p.param); });

TEST_P(AnalyticSuiteScheme, EveryCaseRunsAtEveryRatioAtItsOwnCriticalStep) {
  const std::vector<AnalyticResult>& results = suite(GetParam());
  for (const std::string& name : analytic_case_names()) {
    double dt_c = NAN;
    int runs = 0;
    for (const AnalyticResult& r : results) {
      if (r.case_name != name) continue;
      ++runs;
      EXPECT_EQ(r.scheme, scheme_name(GetParam()));
      EXPECT_TRUE(std::isfinite(r.measured) && std::isfinite(r.error)) << r.quantity << " at " << r.dt_ratio;
      EXPECT_GT(r.wall_s, 0.0);
      if (std::isnan(dt_c)) dt_c = r.dt / r.dt_ratio;
      EXPECT_NEAR(r.dt / r.dt_ratio, dt_c, 1e-12 * dt_c) << name;  // one Δt_c per scene
      // Δt_c = 2 sqrt(m/kn)(sqrt(1 + ζ²) - ζ) lies between 0.52 (e = 0.05) and 1 of 2 sqrt(m/kn) = 0.0177 s.
      EXPECT_GT(dt_c, 0.5 * 0.0177) << name;
      EXPECT_LT(dt_c, 0.0178) << name;
    }
    EXPECT_GE(runs, 5) << name;
  }
  // 22 quantities, each at the five ratios.
  EXPECT_EQ(results.size(), 22u * 5u);
  EXPECT_EQ(observed_orders(results).size(), 22u);
}

TEST_P(AnalyticSuiteScheme, OneRatioRunsEveryCaseOnce) {
  const std::vector<AnalyticResult> one = run_analytic_at(0.2, GetParam());
  EXPECT_EQ(one.size(), 22u);
  for (const AnalyticResult& r : one) EXPECT_EQ(r.dt_ratio, 0.2);
}

TEST(AnalyticSuite, BothSchemesRunTheSameSceneAtTheSameStep) {
  // Compared at the same Δt, so at the same cost: the critical step is the scheme's neither (model_terms.cpp).
  ASSERT_EQ(semi_suite().size(), lagged_suite().size());
  for (std::size_t k = 0; k < semi_suite().size(); ++k) {
    EXPECT_EQ(semi_suite()[k].quantity, lagged_suite()[k].quantity);
    EXPECT_EQ(semi_suite()[k].dt, lagged_suite()[k].dt) << semi_suite()[k].quantity;
    // (The stack's worst contact is the one furthest off, which each scheme finds for itself.)
    if (semi_suite()[k].quantity.find("worst") != std::string::npos) continue;
    EXPECT_EQ(semi_suite()[k].expected, lagged_suite()[k].expected) << semi_suite()[k].quantity;
  }
}

// --- restitution and contact duration (pair, m_eff = m/2) -----------------------------------------------------
//
// Lag model at 0.01 (bound = 1.1 lag + (ω0 Δt)²/6; measured):
//   e = 0.1: e 4.98e-3 -> 5.52e-3 (4.97e-3), duration 5.95e-3 -> 6.58e-3 (5.97e-3)
//   e = 0.5: e 1.31e-3 -> 1.52e-3 (1.29e-3), duration 2.75e-3 -> 3.11e-3 (2.76e-3)
//   e = 0.9: e 4.63e-5 -> 1.76e-4 (1.07e-4), duration 4.68e-4 -> 6.40e-4 (4.99e-4)
// For e = 0.9 the second-order end truncation is larger than the lag at every ratio here, so the bound is
// asserted at all five (at 0.2: 0.051 against 0.038 measured).

void expect_impact_within_lag_bound(double e, double ratio) {
  const AnalyticResult& re = at(lagged_suite(), "restitution e=" + format_double(e, "%g"), ratio);
  const AnalyticResult& rt = at(lagged_suite(), "contact duration e=" + format_double(e, "%g"), ratio);
  const double zeta = damping_ratio_from_restitution(e), m = kMass / 2;
  const Clipped exact = clipped(zeta, kKn, m, 1.0), lagged = lag_model(zeta, m, 1.0, re.dt);
  const double second = std::pow(std::sqrt(kKn / m) * re.dt, 2) / 6.0;
  SCOPED_TRACE(::testing::Message() << "e = " << e << ", dt/dt_c = " << ratio);
  EXPECT_NEAR(re.expected, exact.e, 1e-12);  // the library's closed forms, checked against these
  EXPECT_NEAR(rt.expected, exact.t_c, 1e-12 * exact.t_c);
  EXPECT_LE(re.error, 1.1 * relative(lagged.e, exact.e) + second);
  EXPECT_LE(rt.error, 1.1 * relative(lagged.t_c, exact.t_c) + second);
  // Both lagged and truncated, the simulated contact ends early and dissipates more: e and t_c fall short.
  EXPECT_LT(re.measured, re.expected);
  EXPECT_LT(rt.measured, rt.expected);
}

TEST(AnalyticLaggedRestitution, ErrorAtOnePercentOfTheCriticalStepIsTheDashpotLag) {
  for (double e : {0.1, 0.5, 0.9}) expect_impact_within_lag_bound(e, 0.01);
}

TEST(AnalyticLaggedRestitution, LightDampingStaysWithinTheLagAndTruncationBoundAtEveryRatio) {
  for (double ratio : ratios()) expect_impact_within_lag_bound(0.9, ratio);
}

// --- oblique impact on a wall (m_eff = m, e = 0.5) ------------------------------------------------------------

TEST(AnalyticLaggedOblique, SlidingBranchLosesMuTimesTheNormalImpulse) {
  // Lag model at 0.01: Δv_t 3.27e-4 -> bound 4.04e-4 (measured 3.29e-4); Δω 3.08e-4 -> 3.82e-4 (3.10e-4).
  const AnalyticResult& dv = at(lagged_suite(), "oblique sliding tangential velocity change", 0.01);
  const AnalyticResult& dw = at(lagged_suite(), "oblique sliding spin change", 0.01);
  const double zeta = damping_ratio_from_restitution(0.5), mu = 0.1;
  const Clipped exact = clipped(zeta, kKn, kMass, 1.0), lagged = lag_model(zeta, kMass, 1.0, dv.dt);
  const auto spin = [&](const Clipped& c) { return -mu / kInertia * (kR * kMass * (1 + c.e) - 0.5 * c.load_overlap); };
  EXPECT_NEAR(dv.expected, -mu * (1 + exact.e), 1e-12);
  EXPECT_NEAR(dw.expected, spin(exact), 1e-9);  // the analytic ∫ fn δ dt against Simpson's
  // The lever r - δ/2 is what the closed form needs: with r the spin would be 0.55 % larger.
  EXPECT_GT(relative(-mu * kR * kMass * (1 + exact.e) / kInertia, dw.expected), 5e-3);
  const double second = std::pow(std::sqrt(kKn / kMass) * dv.dt, 2) / 6.0;
  EXPECT_LE(dv.error, 1.1 * relative(-mu * (1 + lagged.e), -mu * (1 + exact.e)) + second);
  EXPECT_LE(dw.error, 1.1 * relative(spin(lagged), spin(exact)) + second);
}

TEST(AnalyticLaggedOblique, TheSlidingReferenceMatchesTheClosedForm) {
  // The integrator behind the sticking branch's reference, on the branch that has a closed form.
  const ObliqueOutcome ref = oblique_impact_reference(kR, 1.0, 1.0, 0.5, 0.1, 1 << 16);
  const AnalyticResult& dv = at(lagged_suite(), "oblique sliding tangential velocity change", 0.01);
  const AnalyticResult& dw = at(lagged_suite(), "oblique sliding spin change", 0.01);
  EXPECT_NEAR(ref.dvt, dv.expected, 1e-9 * std::abs(dv.expected));
  EXPECT_NEAR(ref.domega, dw.expected, 1e-9 * std::abs(dw.expected));
}

TEST(AnalyticLaggedOblique, StickingBranchStaysBelowTheCoulombBoundAndNearItsReference) {
  const AnalyticResult& dv = at(lagged_suite(), "oblique sticking tangential velocity change", 0.01);
  const AnalyticResult& dw = at(lagged_suite(), "oblique sticking spin change", 0.01);
  const double e = clipped(damping_ratio_from_restitution(0.5), kKn, kMass, 1.0).e;
  // The branch: the tangential impulse is below mu P (P = m (1 + e) vn, mu = 0.5), and neither the rigid
  // sticking result (-vt/3: the tangential spring gives back what it stored) nor a reversal of vt.
  EXPECT_LT(std::abs(dv.expected), 0.5 * (1 + e) * 1.0);
  EXPECT_GT(relative(dv.expected, -0.2 / 3), 0.2);
  EXPECT_LT(dv.expected, 0.0);
  EXPECT_GT(dv.expected, -0.2);
  // Bound 1e-3 at 0.01: twice the sliding branch's lag error, 3.3e-4 (the tangential dashpot lags as well,
  // with ζt = sqrt(3) ζ), plus the midpoint truncation at the stick-to-slip switch and at the end of the
  // contact, each <= μ |dfn/dt| Δt²/8 / (m |Δv_t|) = 1e-4 with |dfn/dt| ~ kn e vn. Measured 4.0e-4, 4.3e-4.
  EXPECT_LT(dv.error, 1e-3);
  EXPECT_LT(dw.error, 1e-3);
}

// --- drag -----------------------------------------------------------------------------------------------------

TEST(AnalyticLaggedDrag, InverseSpeedSlopeIsExplicitEulerOnTheDrag) {
  // Explicit Euler on v' = -c v² adds c v Δt per step to 1/v's slope, largest at the start (v = 1 m/s):
  // bound c Δt = 0.891 * 1.75e-4 = 1.56e-4 at 0.01 (measured 1.28e-4, the mean speed being ~0.82 m/s).
  const AnalyticResult& r = at(lagged_suite(), "drag decay slope of 1/v", 0.01);
  EXPECT_LE(r.error, r.expected * 1.0 * r.dt);
  EXPECT_GT(r.measured, r.expected);  // Euler's 1/v grows faster than the exact one
}

// --- quantities the step reproduces exactly -------------------------------------------------------------------

TEST_P(AnalyticSuiteScheme, ConstantForcePhasesAndEquilibriaMeetTheirClosedFormToRoundingAtEveryRatio) {
  // Accelerations on the incline (rolling, sliding, near the origin and 10 km away), the slide-to-roll time
  // and speed, the stack's overlaps: every force is constant in the measured phase, which the leapfrog
  // integrates exactly at any Δt, so the errors are rounding: below kRoundingLevel (1e-9; see its comment for
  // the largest rounding these cases can show, 3e-9 for one overlap 10 km out). Measured: <= 2e-13 near the
  // origin, <= 3e-12 at 10 km (float state would be off by O(1) there: its spacing, 1e-3 m, exceeds the
  // 6.7e-4 m overlap), <= 2e-11 for the stack (its floor, C ulp(y)/(2 Δt kn)). The semi-implicit scheme's
  // velocity half a step on is exact under constant forces too, and its first step is a lagged one (no step
  // before it to predict from), so it meets them alike. The one difference: the lagged slip stops half a step
  // late (the test below), so the slide-to-roll time is exact under the semi-implicit scheme only.
  int exact = 0;
  for (const AnalyticResult& r : suite(GetParam())) {
    if (r.expected_order != 0) continue;
    ++exact;
    EXPECT_LT(r.error, kRoundingLevel) << r.quantity << " at " << r.dt_ratio;
  }
  EXPECT_EQ(exact, (GetParam() == VelocityScheme::lagged ? 10 : 11) * 5);
}

TEST(AnalyticLaggedSlideToRoll, TheSlipStopsHalfAStepLate) {
  // The scene's velocity is v(-Δt/2), so the closed-form time is t - Δt/2; the lagged scheme reads the slip of
  // half a step before and stops it at t: an error of Δt/2 exactly, to rounding (the interpolated crossing).
  for (double ratio : ratios()) {
    const AnalyticResult& r = at(lagged_suite(), "slide-to-roll time", ratio);
    EXPECT_NEAR(r.measured - r.expected, 0.5 * r.dt, 1e-9 * r.expected) << ratio;
    EXPECT_EQ(r.expected_order, 1);
  }
}

TEST(AnalyticExact, TheLeverArmIsTheModelsRMinusHalfTheOverlap) {
  const std::vector<AnalyticResult>& suite = semi_suite();
  // The closed forms use L = r - δ/2: with L = r the textbook values would be off by 7e-4 .. 2e-3, six
  // orders above the measured errors, so the cases do tell the two levers apart.
  const AnalyticResult& roll = at(suite, "incline rolling acceleration", 0.01);
  EXPECT_GT(relative(2.0 / 3.0 * 9.81 * 0.5, roll.measured), 5e-4);
  const AnalyticResult& t = at(suite, "slide-to-roll time", 0.01);
  EXPECT_GT(relative(2.0 / (3 * 0.2 * 9.81), t.measured), 1e-3);
  const AnalyticResult& v = at(suite, "slide-to-roll final speed", 0.01);
  EXPECT_GT(relative(2.0 * 2.0 / 3.0, v.measured), 5e-4);
}

// --- orders of convergence ------------------------------------------------------------------------------------

TEST(AnalyticLaggedOrder, DissipativeQuantitiesConvergeAtFirstOrder) {
  // The lag model predicts slopes of 1.00 .. 1.02 over 0.01 .. 0.2 for these; the second-order terms are
  // < 5 % of the lag term at 0.2 for e <= 0.5 (e = 0.1: 0.0043 against 0.107), which moves a slope fitted over
  // 1.3 decades by < 0.1. Band [0.9, 1.2]. (Measured 0.97 .. 1.06.)
  for (const std::string q : {"restitution e=0.1", "contact duration e=0.1", "restitution e=0.5",
                              "contact duration e=0.5", "oblique sliding tangential velocity change",
                              "oblique sliding spin change"}) {
    const double order = order_of(lagged_suite(), q);
    EXPECT_GE(order, 0.9) << q;
    EXPECT_LE(order, 1.2) << q;
  }
  // Drag: explicit Euler, error c v Δt (1 + O(c v Δt)), c v Δt <= 3e-3: band [0.95, 1.05]. (Measured 1.00.)
  const double drag = order_of(lagged_suite(), "drag decay slope of 1/v");
  EXPECT_GE(drag, 0.95);
  EXPECT_LE(drag, 1.05);
  // e = 0.9's duration: the lag (first order, 4.7e-4 at 0.01) and the leapfrog's frequency error (second
  // order, (ω0 Δt)²/24 = 3e-5 at 0.01, 1.2e-2 at 0.2) both shorten the contact, so the slope lies between 1
  // and 2. (Measured 1.26.)
  const double duration = order_of(lagged_suite(), "contact duration e=0.9");
  EXPECT_GE(duration, 1.0);
  EXPECT_LE(duration, 2.0);
}

TEST(AnalyticLaggedOrder, LightDampingAndTheStickingBranchAreFirstOrderAtSmallSteps) {
  // Between 0.01 and 0.2 e = 0.9's restitution and the sticking branch scatter (where the contact's end, and
  // the stick-slip switches, fall between two steps changes with Δt, at second order but larger than the lag
  // there), so their order is asserted where the first-order lag dominates: 0.000625 .. 0.0025. For e = 0.9
  // the truncation is at most (ω0 Δt)²/8 = 5.8e-6 at 0.0025 against a lag of 1.16e-5, which can move the
  // slope over two octaves by up to log(1.5)/log(4) = 0.29: band [0.7, 1.3]. (Measured 0.97 and 1.00.)
  std::vector<AnalyticResult> fine;
  for (double ratio : {0.000625, 0.00125, 0.0025}) {
    for (const char* name : {"restitution e=0.9", "oblique impact sticking"}) {
      const std::vector<AnalyticResult> some = run_analytic_case(name, ratio, VelocityScheme::lagged);
      fine.insert(fine.end(), some.begin(), some.end());
    }
  }
  for (const std::string q : {"restitution e=0.9", "oblique sticking tangential velocity change", "oblique sticking spin change"}) {
    const double order = order_of(fine, q);
    EXPECT_GE(order, 0.7) << q;
    EXPECT_LE(order, 1.3) << q;
  }
}

// --- the semi-implicit scheme (the default) -------------------------------------------------------------------
//
// Each touching contact takes its own spring-dashpot at the mean velocity over the step, and a contact that ends
// between two steps gets the impulse the midpoint kick misses (model/contact_law.h): what the dashpots, the slip
// and the drag shape is second order. The bounds are the issue's (26): within 0.5 % at the paper's Δt/Δt_c =
// 0.053 and 2 % at the largest allowed 0.2. Measured: at most 0.12 % (the sticking branch) and 1.2 % (e = 0.9's
// duration, whose leapfrog frequency error (ω0 Δt)²/24 is 1.2 % there).

TEST(AnalyticSemiImplicit, EveryCaseWithinHalfAPercentAtThePapersStepAndTwoPercentAtTheLargestAllowed) {
  int checked = 0;
  for (const AnalyticResult& r : semi_suite()) {
    if (r.dt_ratio == kPaperRatio) {
      EXPECT_LT(r.error, 5e-3) << r.quantity;
      ++checked;
    }
    if (r.dt_ratio == 0.2) {
      EXPECT_LT(r.error, 2e-2) << r.quantity;
    }
  }
  EXPECT_EQ(checked, 22);
}

TEST(AnalyticSemiImplicit, BeatsTheLaggedSchemeWhereTheLagWasTheError) {
  // At the paper's step the lag's first-order term against second-order terms: at least five times smaller for
  // each quantity whose lagged error is the lag. (Measured: 16 to 63 times for the impacts, 850 for the drag; the
  // slide-to-roll time exact.) Not the sticking branch: there both schemes' error at 0.053 is mostly where the
  // stick-slip switches fall between steps (0.12 % against the lagged 0.15 %); it converges at second order
  // (below), the lagged one at first.
  int compared = 0;
  for (const std::string q : {"restitution e=0.1", "contact duration e=0.1", "restitution e=0.5",
                              "contact duration e=0.5", "oblique sliding tangential velocity change",
                              "oblique sliding spin change", "drag decay slope of 1/v", "slide-to-roll time"}) {
    const double lagged = at(lagged_suite(), q, kPaperRatio).error, semi = at(semi_suite(), q, kPaperRatio).error;
    ASSERT_GT(lagged, 5e-4) << q;
    EXPECT_LT(semi, lagged / 5.0) << q << ": " << semi << " against " << lagged;
    ++compared;
  }
  EXPECT_EQ(compared, 8);
}

TEST(AnalyticSemiImplicitOrder, WhatTheDashpotsSlipAndDragShapeConvergesAtSecondOrder) {
  // The leading error is O(Δt²); the next terms are O(ω0 Δt) of it, ω0 Δt <= 0.55 at 0.2, which can move a slope
  // fitted over 1.3 decades by log(1.55)/log(20) = 0.15 either way, and where the contact's end falls between
  // steps adds a little scatter: band [1.8, 2.5]. (Measured 1.91 .. 2.34.)
  for (const std::string q : {"restitution e=0.1", "contact duration e=0.1", "restitution e=0.5",
                              "contact duration e=0.5", "contact duration e=0.9",
                              "oblique sticking tangential velocity change", "oblique sticking spin change",
                              "oblique sliding tangential velocity change", "oblique sliding spin change",
                              "drag decay slope of 1/v"}) {
    const double order = order_of(semi_suite(), q);
    EXPECT_GE(order, 1.8) << q;
    EXPECT_LE(order, 2.5) << q;
  }
}

TEST(AnalyticSemiImplicitOrder, LightDampingsRestitutionIsSecondOrderAtSmallSteps) {
  // e = 0.9's restitution error is below 5e-4 at every ratio; above 0.05 the end's impulse, exact only for a
  // force linear through zero, leaves a remainder that varies with where the end falls between steps, and the
  // errors scatter (order 1.7 over 0.01 .. 0.2). Below, the second-order term shows: over 0.0025 .. 0.02 the same
  // band as above.
  std::vector<AnalyticResult> fine;
  for (double ratio : {0.0025, 0.005, 0.01, 0.02}) {
    const std::vector<AnalyticResult> some = run_analytic_case("restitution e=0.9", ratio, VelocityScheme::semi_implicit);
    fine.insert(fine.end(), some.begin(), some.end());
  }
  const double order = order_of(fine, "restitution e=0.9");
  EXPECT_GE(order, 1.8);
  EXPECT_LE(order, 2.5);
}

// --- the report -----------------------------------------------------------------------------------------------

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

TEST(AnalyticReport, WritesTheCsvsWithTheirHeadersAndThePlot) {
  test_support::TempDir dir("analytic_report");
  std::ostringstream warnings;
  std::vector<AnalyticResult> both = semi_suite();
  both.insert(both.end(), lagged_suite().begin(), lagged_suite().end());
  const AnalyticFiles files = write_analytic_report(dir.path(), both, warnings);
  const std::vector<std::string> csv = lines_of(read_file(dir / "analytic.csv"));
  ASSERT_GE(csv.size(), 4u);
  EXPECT_EQ(csv[0].rfind("# debrisbox " + std::string(kVersion) + ", debrisbox verify", 0), 0u) << csv[0];
  std::size_t header = 0;
  while (header < csv.size() && csv[header].rfind("#", 0) == 0) ++header;
  ASSERT_LT(header, csv.size());
  EXPECT_GE(header, 2u);  // the version line and what the columns mean
  EXPECT_EQ(csv[header], "scheme,case,quantity,closed_form,dt_ratio,dt_s,expected,measured,error,wall_time_s");
  EXPECT_EQ(csv.size() - header - 1, both.size());
  EXPECT_EQ(csv[header + 1].rfind("semi_implicit,restitution e=0.1,restitution e=0.1,\"e_clip = ", 0), 0u) << csv[header + 1];
  EXPECT_EQ(csv.back().rfind("lagged,incline sliding 10 km,", 0), 0u) << csv.back();

  const std::vector<std::string> order = lines_of(read_file(dir / "analytic_order.csv"));
  header = 0;
  while (header < order.size() && order[header].rfind("#", 0) == 0) ++header;
  ASSERT_LT(header, order.size());
  EXPECT_EQ(order[0].rfind("# debrisbox " + std::string(kVersion), 0), 0u);
  EXPECT_EQ(order[header], "scheme,quantity,expected_order,observed_order,points_used,points_at_rounding_level,note");
  EXPECT_EQ(order.size() - header - 1, 2 * 22u);
  EXPECT_EQ(order[header + 1].rfind("semi_implicit,restitution e=0.1,2,", 0), 0u) << order[header + 1];
  EXPECT_EQ(order[header + 23].rfind("lagged,restitution e=0.1,1,", 0), 0u) << order[header + 23];

  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not on PATH: the plot is not checked";
  EXPECT_EQ(files.plot, dir / "plots" / "analytic_error.png");
  EXPECT_GT(std::filesystem::file_size(dir / "plots" / "analytic_error.png"), 1000u);
  EXPECT_TRUE(std::filesystem::exists(dir / "plots" / "analytic_error.gp"));
  EXPECT_EQ(warnings.str(), "");
}

TEST(AnalyticReport, AMissingGnuplotCostsOnlyThePlot) {
  test_support::TempDir dir("analytic_report");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", dir.path().c_str(), 1);  // an empty folder: no gnuplot
  std::ostringstream warnings;
  const AnalyticFiles files = write_analytic_report(dir.path(), run_analytic_at(0.2), warnings);
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(files.plot.empty());
  EXPECT_EQ(warnings.str().rfind("warning: no analytic plot: ", 0), 0u) << warnings.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "analytic.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "analytic_order.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "analytic_error.png"));
}

TEST(AnalyticReport, TheErrorPlotHasALinePerQuantityAndBothReferenceSlopes) {
  const std::string body = analytic_error_plot(lagged_suite());
  EXPECT_NE(body.find("set logscale xy"), std::string::npos);
  EXPECT_NE(body.find("title 'slope 1'"), std::string::npos);
  EXPECT_NE(body.find("title 'slope 2'"), std::string::npos);
  EXPECT_NE(body.find("$q22 << EOD"), std::string::npos);  // every quantity has an error above zero somewhere
  EXPECT_EQ(body.find("$q23"), std::string::npos);
}

TEST(AnalyticReport, TablesNameEveryQuantity) {
  const std::vector<AnalyticResult> one = run_analytic_at(0.2);
  const std::string table = analytic_table(one), orders = order_table(observed_orders(lagged_suite()));
  for (const AnalyticResult& r : one) {
    EXPECT_NE(table.find(r.quantity), std::string::npos) << r.quantity;
    EXPECT_NE(orders.find(r.quantity), std::string::npos) << r.quantity;
  }
}

}  // namespace
}  // namespace debrisbox
