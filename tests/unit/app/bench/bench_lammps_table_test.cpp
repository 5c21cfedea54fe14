// `bench --vs-lammps`'s pure parts (src/app/bench/bench_lammps_table.h, src/app/bench/lammps_process.h): the options it
// refuses, the cases it plans, medians and ratios, the table and CSV, LAMMPS's loop-time and version lines, and
// finding a program on PATH (src/process/program_path.h). No timing: nothing here runs LAMMPS or measures a clock.
#include "app/bench/bench_lammps_table.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>

#include "app/bench/lammps_process.h"
#include "process/program_path.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

TEST(BenchVsLammps, TheDefaultOptionsRunTheFlowThenThreePiles) {
  const VsLammpsOptions options;
  EXPECT_FALSE(vs_lammps_option_error(options));
  const std::vector<VsLammpsCase> plan = plan_vs_lammps(options);
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(plan[0].name, "flow");
  EXPECT_EQ(plan[0].disks, 1000);
  EXPECT_EQ(plan[1].name, "pile");
  EXPECT_EQ(plan[3].disks, 100000);
  EXPECT_EQ(plan[0].steps, 10000) << "1e7 particle-steps";
  EXPECT_EQ(plan[2].steps, 1000);
  EXPECT_EQ(plan[3].steps, 100);
  EXPECT_EQ(default_steps(1000000), 100) << "never fewer than 100 steps";
  EXPECT_EQ(default_steps(3000), 3300) << "rounded down to hundreds";
}

TEST(BenchVsLammps, StepsAndCasesGivenAreWhatRuns) {
  VsLammpsOptions options;
  options.cases = {"pile"};
  options.sizes = {500};
  options.steps = 300;
  const std::vector<VsLammpsCase> plan = plan_vs_lammps(options);
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_EQ(plan[0].name, "pile");
  EXPECT_EQ(plan[0].disks, 500);
  EXPECT_EQ(plan[0].steps, 300);
}

TEST(BenchVsLammps, OptionsThatCannotRunAreRefusedNamingTheOption) {
  const auto error = [](auto change) {
    VsLammpsOptions o;
    change(o);
    return vs_lammps_option_error(o).value_or("");
  };
  EXPECT_NE(error([](VsLammpsOptions& o) { o.cases = {"collapse"}; }).find("--case"), std::string::npos);
  EXPECT_NE(error([](VsLammpsOptions& o) { o.cases = {}; }).find("--case"), std::string::npos);
  EXPECT_NE(error([](VsLammpsOptions& o) { o.sizes = {}; }).find("--sizes"), std::string::npos);
  EXPECT_NE(error([](VsLammpsOptions& o) { o.sizes = {1000, 5}; }).find("--sizes"), std::string::npos);
  EXPECT_NE(error([](VsLammpsOptions& o) { o.steps = -1; }).find("--steps"), std::string::npos);
  EXPECT_NE(error([](VsLammpsOptions& o) { o.repetitions = 0; }).find("--repetitions"), std::string::npos);
  EXPECT_EQ(error([](VsLammpsOptions& o) {
              o.cases = {"flow"};
              o.sizes = {};
            }),
            "")
      << "the flow alone needs no pile size";
}

TEST(BenchVsLammps, RatesAreParticleStepsOverTheMedianTime) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
  CaseTimes t{"pile", 1000, 0, 2000, {0.1, 0.5, 0.2}, {0.4, 0.9, 0.5}, {0.25, 0.3, 0.2}};
  const CaseRow r = summarise(t);
  EXPECT_EQ(r.repetitions, 3);
  EXPECT_DOUBLE_EQ(r.debrisbox_rate, 2e6 / 0.2);
  EXPECT_DOUBLE_EQ(r.lammps1_rate, 2e6 / 0.5);
  EXPECT_DOUBLE_EQ(r.lammps2_rate, 2e6 / 0.25);
  EXPECT_DOUBLE_EQ(r.ratio1, 2.5) << "debrisbox / LAMMPS: above 1, debrisbox is faster";
  EXPECT_DOUBLE_EQ(r.ratio2, 1.25);
}

TEST(BenchVsLammps, TheTableAndTheCsvSayEveryRow) {
  const CaseRow flow = summarise({"flow", 1000, 280, 20000, {1.0}, {4.0}, {2.0}});
  const CaseRow pile = summarise({"pile", 100000, 0, 200, {1.0}, {2.0}, {1.0}});
  const std::string table = vs_lammps_table({flow, pile});
  EXPECT_EQ(table.substr(0, table.find('\n') + 1), vs_lammps_header());
  EXPECT_NE(table.find("flow on a bed      1000    280   20000        20.00         5.00    4.00"), std::string::npos)
      << table;
  EXPECT_NE(table.find("pile             100000      0     200        20.00        10.00    2.00         20.00    1.00"),
            std::string::npos)
      << table;
  const std::string csv = vs_lammps_csv({flow, pile}, "0.6.0", "29 Sep 2021 - Update 2");
  EXPECT_EQ(csv.rfind("# debrisbox 0.6.0 bench --vs-lammps against LAMMPS (29 Sep 2021 - Update 2)", 0), 0u) << csv;
  EXPECT_NE(csv.find("\ncase,n_mobile,n_fixed,steps,repetitions,debrisbox_particle_steps_per_s,"), std::string::npos);
  EXPECT_NE(csv.find("\nflow,1000,280,20000,1,2e+07,5e+06,4,1e+07,2\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\npile,100000,0,200,1,2e+07,1e+07,2,2e+07,1\n"), std::string::npos) << csv;
}

TEST(BenchVsLammps, LoopTimeIsTheLastLoopLineOfTheLog) {
  const std::string log =
      "LAMMPS (29 Sep 2021 - Update 2)\nSetting up Verlet run ...\n"
      "Loop time of 0.5 on 1 procs for 10 steps with 100 atoms\n\n"
      "Loop time of 2.25 on 2 procs for 2000 steps with 1280 atoms\n\n99.7% CPU use\n";
  const auto loop = parse_loop_time(log);
  ASSERT_TRUE(loop);
  EXPECT_DOUBLE_EQ(loop->seconds, 2.25);
  EXPECT_EQ(loop->procs, 2);
  EXPECT_EQ(loop->steps, 2000);
  EXPECT_EQ(loop->atoms, 1280);
  EXPECT_FALSE(parse_loop_time("ERROR: Lost atoms: original 100 current 99\n"));
  EXPECT_EQ(parse_lammps_version(log), "29 Sep 2021 - Update 2");
  EXPECT_EQ(parse_lammps_version("ERROR: no version here\n"), "unknown");
}

TEST(BenchVsLammps, AProgramIsFoundOnPathOnlyWhenExecutable) {
  test_support::TempDir dir("bench_lammps_path");
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  std::ofstream(dir / "a" / "lmp") << "#!/bin/sh\n";  // not executable
  std::ofstream(dir / "b" / "lmp") << "#!/bin/sh\n";
  ::chmod((dir / "b" / "lmp").c_str(), 0755);
  const std::string path = (dir / "a").string() + ":" + (dir / "b").string();
  EXPECT_EQ(find_on_path("lmp", path), dir / "b" / "lmp");
  EXPECT_FALSE(find_on_path("mpirun", path));
  EXPECT_FALSE(find_on_path("lmp", ""));
}

}  // namespace
}  // namespace debrisbox
