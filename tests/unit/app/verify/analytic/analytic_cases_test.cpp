// The analytic cases of `debrisbox verify` (src/app/verify/analytic/analytic_cases.h) as a module: their names, the
// refusals, one case's results at a coarse step (fields, its closed form, its error), the reference of an oblique
// impact without friction, and the order fit on made-up errors. (Every case against its closed form across
// Δt/Δt_c, with the bounds derived for each: tests/verify/analytic_test.cpp.)
#include "app/verify/analytic/analytic_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/contact_law.h"

namespace debrisbox {
namespace {

TEST(AnalyticCases, TheSuitesCasesInTheirOrder) {
  const std::vector<std::string> names = analytic_case_names();
  ASSERT_EQ(names.size(), 12u);
  EXPECT_EQ(names.front(), "restitution e=0.1");
  EXPECT_EQ(names[6], "oblique impact sticking");
  EXPECT_EQ(names.back(), "incline sliding 10 km");
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size()) << "unique";
}

TEST(AnalyticCases, AnUnknownCaseAndARatioOutsideZeroToOneAreRefused) {
  EXPECT_THROW(run_analytic_case("no such case", 0.01), std::invalid_argument);
  EXPECT_THROW(run_analytic_case("restitution e=0.5", 0.0), std::invalid_argument);
  EXPECT_THROW(run_analytic_case("restitution e=0.5", 1.5), std::invalid_argument);
  EXPECT_THROW(run_analytic_case("restitution e=0.5", NAN), std::invalid_argument);
}

TEST(AnalyticCases, ACaseReportsEachQuantityAgainstItsClosedForm) {
  const std::vector<AnalyticResult> results = run_analytic_case("restitution e=0.5", 0.2);
  ASSERT_EQ(results.size(), 2u);
  const AnalyticResult& e = results[0];
  EXPECT_EQ(e.case_name, "restitution e=0.5");
  EXPECT_EQ(e.quantity, "restitution e=0.5");
  EXPECT_EQ(results[1].quantity, "contact duration e=0.5");
  EXPECT_EQ(e.dt_ratio, 0.2);
  EXPECT_GT(e.dt, 0.0);
  EXPECT_EQ(e.expected_order, 2) << "a dashpot shapes it, at the semi-implicit scheme's order";
  EXPECT_EQ(e.scheme, "semi_implicit");
  EXPECT_EQ(run_analytic_case("restitution e=0.5", 0.2, VelocityScheme::lagged)[0].expected_order, 1);
  EXPECT_FALSE(e.closed_form.empty());
  // The clipped spring-dashpot's restitution (Fn = max(kn d + eta d', 0) leaves the contact before d = 0):
  // e = exp(-b phi) (b sin phi - cos phi), b = zeta / sqrt(1 - zeta^2), phi = pi - atan2(2 zeta sqrt(1 - zeta^2),
  // 1 - 2 zeta^2), with the zeta that gives the unclipped contact e = 0.5.
  const double zeta = damping_ratio_from_restitution(0.5), b = zeta / std::sqrt(1 - zeta * zeta);
  const double phi = M_PI - std::atan2(2 * zeta * std::sqrt(1 - zeta * zeta), 1 - 2 * zeta * zeta);
  EXPECT_NEAR(e.expected, std::exp(-b * phi) * (b * std::sin(phi) - std::cos(phi)), 1e-12);
  EXPECT_DOUBLE_EQ(e.error, std::abs(e.measured - e.expected) / std::abs(e.expected));
  EXPECT_GT(e.error, 1e-4) << "a fifth of the critical step errs";
  EXPECT_LT(e.error, 0.2);
  EXPECT_EQ(e.wall_s, results[1].wall_s) << "one run, shared";
  EXPECT_EQ(run_analytic_at(0.2).size(), 22u) << "every case once";
}

TEST(AnalyticCases, AnObliqueImpactWithoutFrictionChangesNeitherTheTangentialVelocityNorTheSpin) {
  const ObliqueOutcome o = oblique_impact_reference(0.3, 1.0, 2.0, 0.5, 0.0, 200);
  EXPECT_EQ(o.dvt, 0.0);
  EXPECT_EQ(o.domega, 0.0);
  const ObliqueOutcome rough = oblique_impact_reference(0.3, 1.0, 2.0, 0.5, 0.5, 200);
  EXPECT_LT(rough.dvt, 0.0) << "friction slows the tangential motion";
  EXPECT_LT(rough.domega, 0.0) << "and spins the disk clockwise, rolling along +x";
}

TEST(AnalyticCases, TheObservedOrderIsTheSlopeOfLogErrorAgainstLogStepLeavingOutRounding) {
  std::vector<AnalyticResult> made;
  for (double ratio : {0.01, 0.02, 0.04, 0.08}) {
    AnalyticResult first, second, exact;
    first.quantity = "first";
    first.expected_order = 1;
    first.dt = ratio;
    first.error = 3.0 * ratio;
    second.quantity = "second";
    second.expected_order = 2;
    second.dt = ratio;
    second.error = ratio * ratio;
    exact.quantity = "exact";
    exact.dt = ratio;
    exact.error = ratio == 0.08 ? 1e-6 : 1e-14;  // one point above the rounding level
    made.insert(made.end(), {first, second, exact});
  }
  const std::vector<ObservedOrder> orders = observed_orders(made);
  ASSERT_EQ(orders.size(), 3u);
  EXPECT_EQ(orders[0].quantity, "first");
  EXPECT_NEAR(orders[0].order, 1.0, 1e-12);
  EXPECT_EQ(orders[0].points, 4u);
  EXPECT_NEAR(orders[1].order, 2.0, 1e-12);
  EXPECT_EQ(orders[1].expected_order, 2);
  EXPECT_TRUE(std::isnan(orders[2].order));  // one point: no slope
  EXPECT_EQ(orders[2].points, 1u);
  EXPECT_EQ(orders[2].rounding, 3u);
}

}  // namespace
}  // namespace debrisbox
