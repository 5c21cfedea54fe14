// Running one scene's study of `debrisbox verify` (src/app/verify/verify_runs.h): the perturbation group's values,
// the rows read back from a sweep.csv, and a whole study whose every run is the test binary that
// unit/support/sweep_child_guard.h ends at once: each group's records, in plan order, with the failure's status
// and message.
#include "app/verify/verify_runs.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "app/verify/verify_plan.h"
#include "unit/support/expect.h"
#include "unit/support/sweep_child_guard.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::TempDir;
using test_support::write_text;

TEST(VerifyRuns, ThePerturbationsAreOneSetOfValuesSeededOneToN) {
  EXPECT_EQ(perturbation_values(1e-9, 3), R"({"displacement":1e-09,"seed":1},{"displacement":1e-09,"seed":2},)"
                                          R"({"displacement":1e-09,"seed":3})");
  EXPECT_EQ(perturbation_values(0.1, 1), R"({"displacement":0.1,"seed":1})") << "the shortest exact spelling";
}

TEST(VerifyRuns, ASweepsRowsAreReadBackWithTheirStatusAndMessage) {
  TempDir dir("verify_runs");
  write_text(dir / "sweep.csv", "# a sweep\n# of three runs\nrun,/time/dt,seed,exit_status,wall_time_s,message\n"
                                "run-000,1e-4,1,0,0.5,\n"
                                "run-001,2e-4,1,3,0.2,\"watchdog: overlap, at 0.5 s\"\n"
                                "\n"
                                "run-002,4e-4,1,,,not run: the sweep was stopped by SIGINT\n");
  const std::vector<RunRecord> rows = read_sweep_rows(dir / "sweep.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].folder, "run-000");
  EXPECT_EQ(rows[0].status, 0);
  EXPECT_TRUE(rows[0].done());
  EXPECT_EQ(rows[1].status, 3);
  EXPECT_EQ(rows[1].message, "watchdog: overlap, at 0.5 s") << "a quoted cell with a comma";
  EXPECT_FALSE(rows[1].done());
  EXPECT_FALSE(rows[2].status.has_value());
  EXPECT_FALSE(rows[2].done());
  write_text(dir / "odd.csv", "run,status,message\nrun-000,0,\n");
  try {
    read_sweep_rows(dir / "odd.csv");
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "odd.csv").string() + ": no column exit_status");
  }
  EXPECT_THROW(read_sweep_rows(dir / "none.csv"), std::runtime_error);
}

TEST(VerifyRuns, EveryGroupOfAStudyHasItsRecordsInPlanOrder) {
  ASSERT_TRUE(test_support::sweep_child_guard_installed());
  TempDir dir("verify_runs");
  write_text(dir / "flow.json", R"({"particles": {"generator": {"region": {"min": [0, 0], "max": [2, 1]}, "count": 4,
      "median_radius": 0.1, "sigma": 0.1, "min_radius": 0.08, "max_radius": 0.12, "seed": 5}},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 0.01}})");
  SceneStudyPlan plan = plan_scene_study((dir / "flow.json").string(), true);
  ASSERT_EQ(plan.variants.size(), 4u) << "quick: dt x0.5, dt x2, Kn x0.3, lagged";
  plan.variants.erase(plan.variants.begin());  // fewer runs: dt x2, Kn x0.3 and the lagged scheme
  StudySettings st;
  st.dir = dir / "verify";
  st.cache_dir = (dir / "cache").string();
  st.jobs = 2;
  st.seeds = 1;
  st.perturbations = 1;
  st.quiet = true;
  const SceneRuns runs = run_scene_study(plan, st);
  EXPECT_EQ(runs.stop_signal, 0);
  ASSERT_EQ(runs.seeds.size(), 1u);
  ASSERT_EQ(runs.perturbations.size(), 1u);
  ASSERT_EQ(runs.variants.size(), 3u);
  EXPECT_EQ(runs.seeds[0].folder, "flow/seeds/run-000");
  EXPECT_EQ(runs.perturbations[0].folder, "flow/perturbations/run-000");
  EXPECT_EQ(runs.variants[0].folder, "flow/dt/run-000");
  EXPECT_EQ(runs.variants[1].folder, "flow/kn_x0.3/run-000");
  EXPECT_EQ(runs.variants[2].folder, "flow/lagged/run-000");  // its own sweep, not the dt one
  for (const auto* group : {&runs.seeds, &runs.perturbations, &runs.variants}) {
    for (const RunRecord& r : *group) {
      EXPECT_EQ(r.status, test_support::kSweepChildGuardStatus) << r.folder;
      EXPECT_EQ(r.message, test_support::kSweepChildGuardError) << r.folder;
    }
  }
  EXPECT_CONTAINS(test_support::read_text(dir / "verify" / "flow" / "perturbations" / "sweep.csv"),
                  "\nrun-000,\"{\"\"displacement\"\":1e-09,\"\"seed\"\":1}\",");
}

}  // namespace
}  // namespace debrisbox
