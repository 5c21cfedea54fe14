// The terminal report of `debrisbox verify` (src/app/verify/verify_report.h) for the hand-made study of
// study_fixture.h: the scene line, the quantities, a line per variant with its verdict (a failed run's exit status
// instead), the warning when the perturbations did nothing, and the family's advice.
#include "app/verify/verify_report.h"

#include <gtest/gtest.h>

#include <string>

#include "unit/app/verify/study_fixture.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using verify_test::flow_study;

VerifyResult result_of(const SceneStudy& s) {
  VerifyResult r;
  r.displacement = 1e-9;
  r.families = {family_advice(s)};
  return r;
}

// A line of a table: each cell padded to its width.
std::string row(std::initializer_list<std::pair<std::string, std::size_t>> cells) {
  std::string out = "  ";
  for (const auto& [text, width] : cells) out += width ? text + std::string(width - text.size(), ' ') : text;
  return out + "\n";
}

TEST(VerifyReport, TheSceneItsQuantitiesAndEachVariantsVerdict) {
  const SceneStudy s = flow_study();
  const std::string t = scene_report(s, result_of(s));
  EXPECT_EQ(t.rfind("scene flow (scenes/flow.json): 3 seeds, 2 perturbations of 1e-09 m; dt 0.001 s, allowed up to "
                    "0.004 s\n",
                    0),
            0u)
      << t;
  EXPECT_CONTAINS(t, row({{"runout", 34}, {"10", 12}, {"12", 12}, {"2", 12}, {"0.2082", 0}}));
  EXPECT_CONTAINS(t, row({{"dt_x2", 21}, {"0.002", 11}, {"1", 6}, {"6", 9}, {"2.00", 9}, {"0.25 (runout)", 44},
                          {"0.01", 10}, {"0.05", 9}, {"yes (strict: yes)", 0}}));
  EXPECT_CONTAINS(t, row({{"dt_x4", 21}, {"0.004", 11}, {"1", 6}, {"3", 9}, {"4.00", 9}, {"0.50 (runout)", 44},
                          {"0.01", 10}, {"0.05", 9}, {"no", 0}}));
  EXPECT_CONTAINS(t, row({{"perturbation_median", 21}, {"0.001", 11}, {"1", 6}, {"12", 9}, {"1.00", 9}, {"0.10", 44},
                          {"0.01", 10}, {"0.05", 9}}))
      << "the median has no verdict";
  EXPECT_EQ(t.find("warning:"), std::string::npos);
}

TEST(VerifyReport, AFailedRunShowsItsExitStatusAndTheAdviceFollows) {
  SceneRuns runs = verify_test::study_runs();
  runs.variants[1].status = 3;
  runs.variants[1].message = "watchdog";
  const SceneStudy s = study_scene(verify_test::study_plan(), runs);
  const std::string t = scene_report(s, result_of(s));
  EXPECT_CONTAINS(t, row({{"dt_x4", 21}, {"0.004", 11}, {"1", 6}, {"3", 9}, {"4.00", 9}, {"-", 44}, {"0.01", 10},
                          {"0.05", 9}, {"exit 3", 0}}));
  const VerifyResult r = result_of(s);
  for (const std::string& line : advice_lines(r, r.families[0])) EXPECT_CONTAINS(t, "  " + line + "\n");
  VerifyResult elsewhere = r;
  elsewhere.families[0].name = "another";
  EXPECT_EQ(scene_report(s, elsewhere).find(advice_lines(r, r.families[0]).front()), std::string::npos)
      << "another family's advice is not this scene's";
}

TEST(VerifyReport, PerturbationsThatChangedNothingAreWarnedOf) {
  SceneRuns runs = verify_test::study_runs();
  runs.perturbations = {verify_test::done(10, 11), verify_test::done(10, 13)};
  const SceneStudy s = study_scene(verify_test::study_plan(), runs);
  EXPECT_CONTAINS(scene_report(s, result_of(s)), "  warning: every perturbed run equals the reference in every quantity");
}

}  // namespace
}  // namespace debrisbox
