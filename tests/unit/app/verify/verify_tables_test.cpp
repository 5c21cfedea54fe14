// The two tables of `debrisbox verify` (src/app/verify/verify_tables.h) from the hand-made study of
// study_fixture.h: the variant columns of several scenes, scenes.csv's row per quantity and
// frontier.csv's row per variant, the perturbations' median last and without a verdict.
#include "app/verify/verify_tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/format.h"
#include "unit/app/verify/study_fixture.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using verify_test::flow_study;

TEST(VerifyTables, TheVariantColumnsAreEveryScenesInOrderOfFirstAppearance) {
  SceneStudy other = flow_study();
  other.name = "other";
  other.verdicts.erase(other.verdicts.begin() + 1);  // no dt_x2
  VariantVerdict x8;
  x8.name = "dt_x8";
  other.verdicts.insert(other.verdicts.end() - 1, x8);
  EXPECT_EQ(variant_columns({flow_study(), other}), (std::vector<std::string>{"dt_x2", "dt_x4", "kn_x0.3", "dt_x8"}));
  EXPECT_EQ(variant_columns({}), std::vector<std::string>{});
}

TEST(VerifyTables, ScenesCsvHasARowPerQuantityWithEachVariantsErrors) {
  const SceneStudy s = flow_study();
  const std::string text = scenes_csv({"debrisbox test", "second line"}, {s});
  EXPECT_EQ(text.rfind("# debrisbox test\n# second line\nscene,quantity,reference,seed_mean,seed_spread,seed_runs,"
                       "perturbation_spread,perturbation_runs,chaos_error,dt_x2_value,dt_x2_error_seed,"
                       "dt_x2_error_perturbation,dt_x4_value,",
                       0),
            0u)
      << text;
  const double p = s.quantities[0].perturbation_spread;
  EXPECT_CONTAINS(text, "\nflow,runout,10,12,2,3," + format_double(p, "%.9g") + ",3,0.15,10.5,0.25," +
                            format_double(0.5 / p, "%.9g") + ",11,0.5,");
  SceneStudy missing = flow_study();
  missing.name = "without";
  missing.verdicts.erase(missing.verdicts.begin() + 2);  // no dt_x4
  const std::string two = scenes_csv({}, {flow_study(), missing});
  const std::string row = two.substr(two.find("\nwithout,"));
  EXPECT_CONTAINS(row, ",0.25,") << "dt_x2's cells";
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(two.begin(), two.begin() + two.find('\n'), ','))
      << "as many cells as the header";
}

TEST(VerifyTables, FrontierCsvHasTheReferenceFirstAndThePerturbationsMedianLast) {
  const SceneStudy s = flow_study();
  const std::string text = frontier_csv({"c"}, {s});
  EXPECT_CONTAINS(text, "\nscene,variant,dt_s,dt_factor,kn_factor,exit_status,cpu_time_s,speedup,largest_error_seed,"
                        "largest_error_seed_quantity,largest_error_perturbation,largest_error_perturbation_quantity,"
                        "chaos_excess,chaos_bound,energy_residual,max_overlap_ratio,within,strictly_within,message\n");
  EXPECT_CONTAINS(text, "\nflow,reference,0.001,1,1,0,12,1,0,,0,,0,0,0.01,0.05,1,1,"
                        "CPU time: the median of the runs at the reference settings\n");
  EXPECT_CONTAINS(text, "\nflow,dt_x2,0.002,2,1,0,6,2,0.25,runout,");
  EXPECT_CONTAINS(text, ",1,1,\n") << "dt_x2 within and strictly within, no message";
  EXPECT_CONTAINS(text, "\nflow,perturbation_median,0.001,1,1,,12,1,0.1,,");
  EXPECT_CONTAINS(text, ",,,median over the 2 perturbed runs of the reference (chaos alone)\n")
      << "no verdict for the median";
  EXPECT_EQ(text.substr(text.size() - 1), "\n");
}

}  // namespace
}  // namespace debrisbox
