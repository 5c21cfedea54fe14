// The contact law (src/model/contact_law.h) branch by branch, against hand-computed values:
// spring_dashpot_coulomb's stick, slip and no-tension branches and their boundaries, the water drag,
// and the restitution -> damping ratio -> dashpot closed forms.
#include "model/contact_law.h"

#include <gtest/gtest.h>

#include <cmath>

namespace debrisbox {
namespace {

// Relative tolerance for values computed with a handful of roundings.
constexpr double kRel = 1e-12;

ContactLaw table_law() {
  ContactLaw law;
  law.kn = 1e6;
  law.ks = 5e5;
  law.mu = 0.5;
  return law;
}

ContactState dashpots(double eta_n, double eta_s, double shear = 0.0) {
  ContactState c;
  c.eta_n = eta_n;
  c.eta_s = eta_s;
  c.shear = shear;
  return c;
}

// ---- normal force ----------------------------------------------------------------------------------

TEST(ContactLaw, NormalForceIsSpringMinusDashpot) {
  ContactState c = dashpots(100.0, 50.0);
  // fn = kn d - eta_n vn = 1e6 * 1e-3 - 100 * (-0.2) = 1000 + 20 (approaching: the dashpot pushes harder).
  const ContactForce f = spring_dashpot_coulomb(table_law(), c, 1e-3, {-0.2, 0.0, -0.2, 0.0, 0.0});
  EXPECT_NEAR(f.fn, 1020.0, 1020.0 * kRel);
  // Separating at 0.2 m/s: 1000 - 20.
  ContactState c2 = dashpots(100.0, 50.0);
  EXPECT_NEAR(spring_dashpot_coulomb(table_law(), c2, 1e-3, {0.2, 0.0, 0.2, 0.0, 0.0}).fn, 980.0, 980.0 * kRel);
}

// ---- stick -------------------------------------------------------------------------------------------

TEST(ContactLaw, StickBranchIsSpringPlusDashpotWithTheSpringAdvancedByVsDt) {
  ContactState c = dashpots(100.0, 50.0, 1e-5);
  // s = 1e-5 + 0.01 * 1e-4 = 1.1e-5; fs = -(5e5 * 1.1e-5 + 50 * 0.01) = -(5.5 + 0.5) = -6.
  // The limit mu fn = 0.5 * 1020 = 510 is far away: the contact sticks.
  const ContactForce f = spring_dashpot_coulomb(table_law(), c, 1e-3, {-0.2, 0.01, -0.2, 0.01, 0.01 * 1e-4});
  EXPECT_NEAR(f.fn, 1020.0, 1020.0 * kRel);
  EXPECT_NEAR(c.shear, 1.1e-5, 1.1e-5 * kRel);
  EXPECT_NEAR(f.fs, -6.0, 6.0 * kRel);
}

TEST(ContactLaw, StickingSpringAccumulatesOverSteps) {
  ContactState c = dashpots(0.0, 50.0);
  ContactForce f;
  for (int k = 0; k < 10; ++k) f = spring_dashpot_coulomb(table_law(), c, 1e-3, {0.0, 0.01, 0.0, 0.01, 0.01 * 1e-4});
  // Ten steps of vs dt = 1e-6: s = 1e-5; fs = -(5e5 * 1e-5 + 50 * 0.01) = -5.5.
  EXPECT_NEAR(c.shear, 1e-5, 1e-5 * 1e-10);
  EXPECT_NEAR(f.fs, -5.5, 5.5 * 1e-10);
  // Sliding back at the same speed undoes it exactly as far as the spring goes.
  for (int k = 0; k < 10; ++k) f = spring_dashpot_coulomb(table_law(), c, 1e-3, {0.0, -0.01, 0.0, -0.01, -0.01 * 1e-4});
  EXPECT_NEAR(c.shear, 0.0, 1e-18);
  EXPECT_NEAR(f.fs, 0.5, 0.5 * 1e-9);  // only the dashpot is left: -(0 + 50 * -0.01)
}

// ---- slip --------------------------------------------------------------------------------------------

TEST(ContactLaw, SlipBranchCapsTheForceAtMuFnAndRescalesTheSpring) {
  ContactState c = dashpots(100.0, 50.0, 2e-3);
  // fn = 1020, limit 510. s = 2e-3 + 0.3 * 1e-4 = 2.03e-3; trial = -(5e5 * 2.03e-3 + 50 * 0.3) = -1030.
  const ContactForce f = spring_dashpot_coulomb(table_law(), c, 1e-3, {-0.2, 0.3, -0.2, 0.3, 0.3 * 1e-4});
  EXPECT_NEAR(f.fn, 1020.0, 1020.0 * kRel);
  EXPECT_NEAR(f.fs, -510.0, 510.0 * kRel);            // |fs| = mu fn, the trial's sign
  EXPECT_NEAR(c.shear, 510.0 / 5e5, 1.02e-3 * kRel);  // s = -fs / ks = 1.02e-3: the spring alone carries it
}

TEST(ContactLaw, SlipForceHasTheSignOfTheTrialForce) {
  ContactState c = dashpots(100.0, 50.0, -2e-3);
  const ContactForce f = spring_dashpot_coulomb(table_law(), c, 1e-3, {-0.2, -0.3, -0.2, -0.3, -0.3 * 1e-4});
  EXPECT_NEAR(f.fs, 510.0, 510.0 * kRel);
  EXPECT_NEAR(c.shear, -1.02e-3, 1.02e-3 * kRel);

  // The documented departure from DESIGN: the direction follows the trial force, not sign(s). Here the
  // dashpot dominates: s = 1e-4 - 1 * 1e-5 = 9e-5 > 0, yet trial = -(5e5 * 9e-5 + 50 * (-1)) = +5.
  // fn = 1e6 * 4e-6 = 4, limit 2: fs = +2 (sign(s) would give -2), s = -2 / 5e5 = -4e-6.
  ContactState d = dashpots(0.0, 50.0, 1e-4);
  const ContactForce g = spring_dashpot_coulomb(table_law(), d, 4e-6, {0.0, -1.0, 0.0, -1.0, -1.0 * 1e-5});
  EXPECT_NEAR(g.fn, 4.0, 4.0 * kRel);
  EXPECT_NEAR(g.fs, 2.0, 2.0 * kRel);
  EXPECT_NEAR(d.shear, -4e-6, 4e-6 * 1e-10);
}

TEST(ContactLaw, DashpotAddsNothingWhileSlipping) {
  // The same slipping step with three tangential dashpots: the force and the rescaled spring are the same.
  for (double eta_s : {0.0, 50.0, 5000.0}) {
    ContactState c = dashpots(100.0, eta_s, 2e-3);
    const ContactForce f = spring_dashpot_coulomb(table_law(), c, 1e-3, {-0.2, 0.3, -0.2, 0.3, 0.3 * 1e-4});
    EXPECT_NEAR(f.fs, -510.0, 510.0 * kRel) << eta_s;
    EXPECT_NEAR(c.shear, 1.02e-3, 1.02e-3 * kRel) << eta_s;
  }
}

TEST(ContactLaw, AfterSlippingTheSpringHoldsTheLimit) {
  ContactState c = dashpots(0.0, 50.0, 2e-3);
  spring_dashpot_coulomb(table_law(), c, 1e-3, {0.0, 0.3, 0.0, 0.3, 0.3 * 1e-4});  // slips: s = 500 / 5e5 = 1e-3
  EXPECT_NEAR(c.shear, 1e-3, 1e-3 * kRel);
  // At rest the next step the spring alone gives -ks s = -500 = -mu fn: still at the limit, not beyond.
  const ContactForce f = spring_dashpot_coulomb(table_law(), c, 1e-3, {0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(f.fs, -500.0, 500.0 * kRel);
  EXPECT_NEAR(c.shear, 1e-3, 1e-3 * kRel);
}

TEST(ContactLaw, AtExactlyTheLimitTheContactSticks) {
  // Exact binary numbers: kn d = 1024 * 2^-10 = 1 = fn, limit mu fn = 0.5. s = 0 + 1 * 2^-10;
  // trial = -(256 * 2^-10 + 0.25 * 1) = -0.5 = -limit exactly. Sticking keeps s = 2^-10; slipping
  // would rescale it to 0.5 / 256 = 2^-9 (the force is -0.5 either way).
  ContactLaw law;
  law.kn = 1024.0;
  law.ks = 256.0;
  law.mu = 0.5;
  ContactState c = dashpots(0.0, 0.25);
  const ContactForce f = spring_dashpot_coulomb(law, c, std::ldexp(1.0, -10), {0.0, 1.0, 0.0, 1.0, 1.0 * std::ldexp(1.0, -10)});
  EXPECT_EQ(f.fn, 1.0);
  EXPECT_EQ(f.fs, -0.5);
  EXPECT_EQ(c.shear, std::ldexp(1.0, -10));
}

TEST(ContactLaw, WithoutATangentialSpringSlipLeavesNoElongation) {
  ContactLaw law = table_law();
  law.ks = 0.0;
  // Sticking: only the dashpot, fs = -50 * 0.1 = -5; s still advances (0.1 * 1e-4).
  ContactState c = dashpots(0.0, 50.0);
  ContactForce f = spring_dashpot_coulomb(law, c, 1e-3, {0.0, 0.1, 0.0, 0.1, 0.1 * 1e-4});
  EXPECT_NEAR(f.fs, -5.0, 5.0 * kRel);
  EXPECT_NEAR(c.shear, 1e-5, 1e-5 * kRel);
  // Slipping: trial -50 * 20 = -1000 beyond 500: fs = -500 and s = 0 (no division by ks = 0).
  ContactState d = dashpots(0.0, 50.0);
  f = spring_dashpot_coulomb(law, d, 1e-3, {0.0, 20.0, 0.0, 20.0, 20.0 * 1e-4});
  EXPECT_NEAR(f.fs, -500.0, 500.0 * kRel);
  EXPECT_EQ(d.shear, 0.0);
}

TEST(ContactLaw, WithoutFrictionThereIsNoTangentialForce) {
  ContactLaw law = table_law();
  law.mu = 0.0;
  ContactState c = dashpots(0.0, 50.0, 3e-4);
  const ContactForce f = spring_dashpot_coulomb(law, c, 1e-3, {0.0, 0.1, 0.0, 0.1, 0.1 * 1e-4});
  EXPECT_EQ(f.fs, 0.0);
  EXPECT_EQ(c.shear, 0.0);
}

// ---- no tension ---------------------------------------------------------------------------------------

TEST(ContactLaw, NoTensionClipsTheNormalForceAndResetsTheShear) {
  // Separating fast: 1e6 * 1e-4 - 100 * 2 = -100 -> 0, no friction, the spring is released, not advanced.
  ContactState c = dashpots(100.0, 50.0, 7e-4);
  const ContactForce f = spring_dashpot_coulomb(table_law(), c, 1e-4, {2.0, 0.3, 2.0, 0.3, 0.3 * 1e-4});
  EXPECT_EQ(f.fn, 0.0);
  EXPECT_EQ(f.fs, 0.0);
  EXPECT_EQ(c.shear, 0.0);
}

TEST(ContactLaw, NormalForceOfExactlyZeroIsClippedToo) {
  // 1024 * 2^-10 - 0.5 * 2 = 0 exactly: the friction limit is zero, so the spring goes.
  ContactLaw law;
  law.kn = 1024.0;
  law.ks = 256.0;
  law.mu = 0.5;
  ContactState c = dashpots(0.5, 0.25, 1e-3);
  const ContactForce f = spring_dashpot_coulomb(law, c, std::ldexp(1.0, -10), {2.0, 1.0, 2.0, 1.0, 1.0 * 1e-4});
  EXPECT_EQ(f.fn, 0.0);
  EXPECT_EQ(f.fs, 0.0);
  EXPECT_EQ(c.shear, 0.0);
}

// ---- water drag ---------------------------------------------------------------------------------------

TEST(WaterDragLaw, OpposesTheRelativeVelocityQuadratically) {
  // k = CD a rho_w / 2, e.g. CD 1.2, a = 2 * 0.1 m, rho_w 1000: k = 120; v = 0.5 m/s -> 30 N/m.
  const double k = 0.5 * 1.2 * (2 * 0.1) * 1000.0;
  EXPECT_NEAR(k, 120.0, 1e-12);
  EXPECT_NEAR(water_drag(k, -0.5), 30.0, 30.0 * kRel);   // approaching (vn < 0): repulsive, +
  EXPECT_NEAR(water_drag(k, 0.5), -30.0, 30.0 * kRel);   // separating: holds back, -
  EXPECT_NEAR(water_drag(k, 1.0), -120.0, 120.0 * kRel); // twice the speed, four times the force
  EXPECT_EQ(water_drag(k, 0.0), 0.0);
  EXPECT_EQ(water_drag(0.0, 3.0), 0.0);                  // dry: nothing
}

// The two velocities of the semi-implicit scheme: the spring advances by the displacement the step made
// (shear_step), the dashpots take the velocity at the step (vn, vs), whichever differs from the other.
TEST(ContactLaw, TheSpringAdvancesByTheStepsDisplacementAndTheDashpotsTakeTheVelocityAtTheStep) {
  ContactState c = dashpots(100.0, 50.0, 1e-5);
  // s = 1e-5 + 2e-6 = 1.2e-5 (the step moved the point by 0.02 m/s x 1e-4 s); fs = -(5e5 * 1.2e-5 + 50 * 0.03)
  // = -(6 + 1.5) = -7.5 with the velocity at the step 0.03 m/s; fn = 1e6 * 1e-3 - 100 * (-0.25) = 1025.
  const ContactForce f = spring_dashpot_coulomb(table_law(), c, 1e-3, {-0.25, 0.03, -0.25, 0.03, 0.02 * 1e-4});
  EXPECT_NEAR(c.shear, 1.2e-5, 1.2e-5 * kRel);
  EXPECT_NEAR(f.fs, -7.5, 7.5 * kRel);
  EXPECT_NEAR(f.fn, 1025.0, 1025.0 * kRel);
}

// A lone contact (no other force on its disks): the velocity at the step is the mean of the velocities before
// and after the step that its own spring and dashpot make, the trapezoidal rule on the dashpot.
TEST(ContactLaw, TheSemiImplicitVelocityOfALoneContactIsTheMeanOverTheStep) {
  const double dt = 1e-4, h = dt / 2, w = 1.0 / 300.0, eta = 5e4, f_last = 2500.0, f_spring = 3000.0, v_moved = -0.8;
  const double v_predicted = v_moved + h * w * f_last;  // the last step's acceleration was this contact's alone
  const double v = semi_implicit_velocity(v_predicted, f_last, f_spring, eta, w, h);
  const double v_after = v_moved + dt * w * (f_spring - eta * v);
  EXPECT_NEAR(v, 0.5 * (v_moved + v_after), 1e-15);
  // (v_moved + h w f_spring) / (1 + h w eta) = (-0.8 + 0.25) / (1 + 25/3) = -0.058928...
  EXPECT_NEAR(v, (-0.8 + h * w * f_spring) / (1.0 + h * w * eta), 1e-15);
  // Undamped, it is the velocity half a step on at the spring's force now.
  EXPECT_NEAR(semi_implicit_velocity(v_predicted, f_last, f_spring, 0.0, w, h), v_moved + h * w * f_spring, 1e-15);
}

TEST(WaterDragLaw, TheDragAtTheStepIsTheExplicitTermAtTheStepWhenItNeitherStopsNorPushes) {
  const double k = 120.0, w = 1.0 / 50.0, dt = 1e-4;  // k |v| dt w = 1e-4 * 0.6 * 120 / 50: far from stiff
  EXPECT_EQ(water_drag_at_step(k, 0.6, 0.5, w, dt), water_drag(k, 0.6)) << "at the step's velocity, not the moved one";
  EXPECT_EQ(water_drag_at_step(k, -0.6, -0.5, w, dt), water_drag(k, -0.6));
}

TEST(WaterDragLaw, TheDragAtTheStepStopsTheMovedVelocityAtMostAndNeverPushesItOn) {
  const double w = 1.0 / 50.0, dt = 1e-4;
  // Stiff: k |v| dt w = 1e7 * 0.5 * 1e-4 / 50 = 10. The force is the one that brings v_moved = 0.4 to rest in the step.
  const double f = water_drag_at_step(1e7, 0.5, 0.4, w, dt);
  EXPECT_DOUBLE_EQ(f * dt * w, -0.4);
  EXPECT_DOUBLE_EQ(water_drag_at_step(1e7, -0.5, -0.4, w, dt) * dt * w, 0.4);
  // The velocity at the step overshot past rest (v_step < 0 < v_moved): the explicit term would push v_moved on; nothing.
  EXPECT_EQ(water_drag_at_step(120.0, -0.1, 0.05, w, dt), 0.0);
  EXPECT_EQ(water_drag_at_step(120.0, 0.1, -0.05, w, dt), 0.0);
  // At rest, a velocity at the step does not start it moving.
  EXPECT_EQ(water_drag_at_step(1e7, 0.3, 0.0, w, dt), 0.0);
}

// ---- restitution and dashpots -------------------------------------------------------------------------

TEST(RestitutionLaw, DampingRatioMatchesTheClosedForm) {
  // zeta = -ln e / sqrt(pi^2 + ln^2 e): e = 0.5 -> 0.693147 / sqrt(9.869604 + 0.480453) = 0.215454.
  EXPECT_NEAR(damping_ratio_from_restitution(0.5), 0.2154537619662468, 1e-15);
  EXPECT_NEAR(damping_ratio_from_restitution(0.1), 0.5911550337988976, 1e-15);
  EXPECT_EQ(damping_ratio_from_restitution(1.0), 0.0);  // elastic: no damping
  EXPECT_GT(damping_ratio_from_restitution(1e-12), 0.99);
  EXPECT_LT(damping_ratio_from_restitution(1e-12), 1.0);
  // Inverse: e = exp(-pi zeta / sqrt(1 - zeta^2)), the rebound of the linear spring-dashpot.
  for (double e : {0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double z = damping_ratio_from_restitution(e);
    EXPECT_NEAR(std::exp(-M_PI * z / std::sqrt(1.0 - z * z)), e, 1e-13) << e;
  }
}

TEST(RestitutionLaw, DashpotIsTwiceZetaTimesTheCriticalScale) {
  // 2 zeta sqrt(m k): zeta 0.5, m 4 kg, k 9 N/m -> 6 N s/m.
  EXPECT_NEAR(dashpot_for_damping_ratio(0.5, 4.0, 9.0), 6.0, 6.0 * kRel);
  // e = 0.5 on a 2 kg effective mass and Kn = 1e6: 2 * 0.2154538 * sqrt(2e6) = 609.395.
  const double eta = dashpot_for_damping_ratio(damping_ratio_from_restitution(0.5), 2.0, 1e6);
  EXPECT_NEAR(eta, 2.0 * 0.2154537619662468 * std::sqrt(2e6), 1e-9);
  EXPECT_NEAR(eta, 609.395, 1e-3);
  // Round trip: the damping ratio of that dashpot is zeta again.
  EXPECT_NEAR(eta / (2.0 * std::sqrt(2.0 * 1e6)), 0.2154537619662468, 1e-15);
  EXPECT_EQ(dashpot_for_damping_ratio(0.0, 2.0, 1e6), 0.0);
}

}  // namespace
}  // namespace debrisbox
