// One scene's study of `debrisbox verify` reduced to numbers (src/app/verify/verify_study.h), from the hand-made run
// records of study_fixture.h (one quantity, the run-out: seeds 10, 12, 14 m, perturbed copies 10.3 and 9.9 m,
// variants Δt x2, x4 and Kn x0.3). Every statistic, each verdict, the perturbations' median and the advice, worked
// out by hand below.
#include "app/verify/verify_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "unit/app/verify/study_fixture.h"

namespace debrisbox {
namespace {

using verify_test::done;

SceneStudyPlan plan() { return verify_test::study_plan(); }
SceneRuns runs() { return verify_test::study_runs(); }

TEST(VerifyStudy, EachQuantityHasItsReferenceSeedSpreadAndPerturbationSpread) {
  const SceneStudy s = study_scene(plan(), runs());
  EXPECT_EQ(s.name, "flow");
  EXPECT_EQ(s.seeds, 3u);
  EXPECT_EQ(s.perturbations, 2u);
  ASSERT_EQ(s.quantities.size(), 1u);
  const QuantityStats& q = s.quantities[0];
  EXPECT_EQ(q.reference, 10.0);
  EXPECT_DOUBLE_EQ(q.seed_mean, 12.0);
  EXPECT_DOUBLE_EQ(q.seed_spread, 2.0) << "sqrt((4 + 0 + 4) / 2)";
  EXPECT_EQ(q.seed_runs, 3u);
  // Over 10.3, 9.9 and the reference 10: mean 10.0667, sum of squares 0.08667, / 2.
  EXPECT_NEAR(q.perturbation_spread, std::sqrt(0.0866666666666667 / 2.0), 1e-12);
  EXPECT_EQ(q.perturbation_runs, 3u);
  EXPECT_NEAR(q.chaos_error, 0.15, 1e-12) << "|10.3 - 10| / 2";
  ASSERT_EQ(q.values.size(), 3u);
  EXPECT_EQ(q.values[1], 11.0);
  EXPECT_DOUBLE_EQ(q.seed_errors[0], 0.25);
  EXPECT_DOUBLE_EQ(q.seed_errors[1], 0.5);
  EXPECT_NEAR(q.perturbation_errors[1], 1.0 / q.perturbation_spread, 1e-12);
  EXPECT_EQ(s.chaos_bound, 0.0) << "no perturbed run strays beyond a third of the seed spread";
  EXPECT_EQ(s.reference_cpu_s, 12.0) << "the median of 10, 12, 14, 11, 13";
  EXPECT_FALSE(s.perturbations_had_no_effect);
}

TEST(VerifyStudy, EachVariantIsJudgedAgainstBothSpreads) {
  const SceneStudy s = study_scene(plan(), runs());
  ASSERT_EQ(s.verdicts.size(), 5u);
  const VariantVerdict& ref = s.verdicts[0];
  EXPECT_EQ(ref.name, "reference");
  EXPECT_EQ(ref.cpu_s, 12.0);
  EXPECT_EQ(ref.speedup, 1.0);
  EXPECT_EQ(ref.largest_seed_error, 0.0);
  EXPECT_EQ(ref.largest_seed_quantity, "") << "no error to name";
  EXPECT_TRUE(ref.within);
  EXPECT_EQ(ref.message, "CPU time: the median of the runs at the reference settings");
  const VariantVerdict& x2 = s.verdicts[1];
  EXPECT_EQ(x2.name, "dt_x2");
  EXPECT_EQ(x2.dt, 2e-3);
  EXPECT_EQ(x2.speedup, 2.0);
  EXPECT_DOUBLE_EQ(x2.largest_seed_error, 0.25);
  EXPECT_EQ(x2.largest_seed_quantity, "runout");
  EXPECT_EQ(x2.chaos_excess, 0.0) << "0.5 m is within a third of the seed spread";
  EXPECT_TRUE(x2.within);
  EXPECT_TRUE(x2.strictly_within);
  const VariantVerdict& x4 = s.verdicts[2];
  // 1 m off: 1/3 m beyond a third of the seed spread, in perturbation spreads.
  EXPECT_NEAR(x4.chaos_excess, (1.0 - 2.0 / 3.0) / s.quantities[0].perturbation_spread, 1e-12);
  EXPECT_FALSE(x4.within);
  EXPECT_FALSE(x4.strictly_within);
  EXPECT_EQ(x4.speedup, 4.0);
  const VariantVerdict& kn = s.verdicts[3];
  EXPECT_EQ(kn.kn_factor, 0.3);
  EXPECT_TRUE(kn.within);
  EXPECT_EQ(kn.speedup, 3.0);
  EXPECT_EQ(kn.energy_residual, 0.01);
  EXPECT_EQ(kn.max_overlap_ratio, 0.05);
}

TEST(VerifyStudy, ThePerturbationsMedianIsWhatChaosAloneDoes) {
  const SceneStudy s = study_scene(plan(), runs());
  const VariantVerdict& m = s.verdicts.back();
  EXPECT_EQ(m.name, "perturbation_median");
  EXPECT_EQ(m.message, "median over the 2 perturbed runs of the reference (chaos alone)");
  EXPECT_EQ(m.cpu_s, 12.0) << "of 11 and 13";
  EXPECT_NEAR(m.largest_seed_error, 0.1, 1e-12) << "of 0.15 and 0.05";
  EXPECT_EQ(m.chaos_excess, 0.0);
}

TEST(VerifyStudy, TheAdviceIsTheLargestDtAndSoftestKnWithEverySmallerStepWithin) {
  const SceneStudy s = study_scene(plan(), runs());
  EXPECT_EQ(s.advice.dt_factor, 2.0) << "x4 is not within";
  EXPECT_EQ(s.advice.dt, 2e-3);
  EXPECT_EQ(s.advice.dt_speedup, 2.0);
  EXPECT_EQ(s.advice.kn_factor, 0.3);
  EXPECT_EQ(s.advice.kn_speedup, 3.0);
  EXPECT_EQ(s.advice.strict_dt_factor, 2.0);
  EXPECT_EQ(s.advice.strict_kn_factor, 0.3);
}

TEST(VerifyStudy, AFailedVariantIsNotWithinAndStopsTheAdviceThere) {
  SceneRuns r = runs();
  r.variants[0].status = 3;
  r.variants[0].message = "watchdog: overlap";
  const SceneStudy s = study_scene(plan(), r);
  const VariantVerdict& x2 = s.verdicts[1];
  EXPECT_EQ(x2.status, 3);
  EXPECT_EQ(x2.message, "watchdog: overlap");
  EXPECT_FALSE(x2.within);
  EXPECT_TRUE(std::isnan(x2.largest_seed_error));
  EXPECT_TRUE(std::isnan(s.quantities[0].values[0]));
  EXPECT_EQ(s.advice.dt_factor, 1.0);
  EXPECT_EQ(s.advice.dt, 1e-3) << "the reference's";
}

TEST(VerifyStudy, PerturbationsEqualToTheReferenceAreSaidToHaveHadNoEffect) {
  SceneRuns r = runs();
  r.perturbations = {done(10, 11), done(10, 13)};
  const SceneStudy s = study_scene(plan(), r);
  EXPECT_TRUE(s.perturbations_had_no_effect);
  EXPECT_EQ(s.quantities[0].perturbation_spread, 0.0);
  EXPECT_TRUE(std::isinf(s.verdicts[2].chaos_excess)) << "any excess over a zero spread";
}

TEST(VerifyStudy, AdviseTakesTheFactorsInOrderWhateverTheirOrderGiven) {
  const auto verdict = [](double dt_factor, double kn_factor, bool within, bool strict) {
    VariantVerdict v;
    v.dt_factor = dt_factor;
    v.kn_factor = kn_factor;
    v.dt = 1e-3 * dt_factor;
    v.speedup = dt_factor / kn_factor;
    v.within = within;
    v.strictly_within = strict;
    return v;
  };
  const std::vector<VariantVerdict> vs = {verdict(8, 1, true, false), verdict(0.5, 1, true, true),
                                          verdict(4, 1, false, false), verdict(2, 1, true, true),
                                          verdict(1, 0.1, true, false), verdict(1, 0.3, true, true)};
  const SceneAdvice a = advise(vs, 1e-3);
  EXPECT_EQ(a.dt_factor, 2.0) << "x8 is within but x4 is not";
  EXPECT_EQ(a.dt, 2e-3);
  EXPECT_EQ(a.kn_factor, 0.1);
  EXPECT_EQ(a.strict_kn_factor, 0.3);
  EXPECT_EQ(a.strict_dt_factor, 2.0);
  EXPECT_EQ(advise({}, 1e-3).dt_factor, 1.0);
}

}  // namespace
}  // namespace debrisbox
