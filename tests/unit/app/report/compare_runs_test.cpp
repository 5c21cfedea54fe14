// `debrisbox compare RUN_A RUN_B` (src/app/report/compare_runs.h) on two hand-made run folders: "dry" whose mean
// flow velocity is 2t m/s and front 10t m, "wet" at t m/s and 5t m, with the summaries' scattering, roughness and
// segregation numbers. The printed table and conclusions, compare_dry.csv in the second run's folder, and exit 2
// for a folder that is not a finished run with an analysis block.
#include "app/report/compare_runs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/exit_status.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::read_text;
using test_support::stderr_of;
using test_support::stdout_of;
using test_support::TempDir;
using test_support::write_text;

struct RunNumbers {
  double velocity_per_s, front_per_s;  // the tables: u = velocity_per_s t, front = front_per_s t, t = 0 .. 8 s
  int isolated;
  double max_height, deviation, initial_slope, final_slope;
};

void write_run(const fs::path& dir, const std::string& name, const RunNumbers& n) {
  write_text(dir / "summary.json", R"({"scene": {"name": ")" + name + R"("}, "analysis": {
      "scattering": {"max_isolated": )" + std::to_string(n.isolated) + R"(, "max_height_above_bed_m": )" +
                                         std::to_string(n.max_height) + R"(},
      "velocity_deviation_rms_mean_m_per_s": )" + std::to_string(n.deviation) + R"(, "velocity_roughness_mean": 0.5,
      "segregation": {"initial": {"slope_m_per_rank": )" + std::to_string(n.initial_slope) + R"(},
                      "final": {"slope_m_per_rank": )" + std::to_string(n.final_slope) + R"(, "intercept_m": 0.4}}}})");
  std::string velocity = "# test\ntime_s,mean_speed_m_per_s,mean_flow_velocity_m_per_s\n";
  std::string series = "# test\ntime_s,front_m\n";
  for (int t = 0; t <= 8; ++t) {
    velocity += std::to_string(t) + ",0," + std::to_string(n.velocity_per_s * t) + "\n";
    series += std::to_string(t) + "," + std::to_string(n.front_per_s * t) + "\n";
  }
  write_text(dir / "mean_velocity.csv", velocity);
  write_text(dir / "series.csv", series);
}

struct Pair {
  TempDir dir{"compare_runs"};
  std::string a = (dir / "dry").string(), b = (dir / "wet").string();
  Pair() {
    write_run(a, "dry", {2, 10, 10, 3, 0.5, -0.001, -0.003});
    write_run(b, "wet", {1, 5, 2, 1, 0.2, -0.001, 0.0});
  }
};

// A line of the table: the label in 34 columns, then each run's value right-aligned in 16.
std::string line(const std::string& label, const std::string& a, const std::string& b) {
  const auto right = [](const std::string& v) { return std::string(16 - v.size(), ' ') + v; };
  return "\n" + label + std::string(34 - label.size(), ' ') + " " + right(a) + " " + right(b) + "\n";
}

TEST(CompareRuns, TheTableHasBothRunsSideBySideOverTheirCommonSpan) {
  const Pair p;
  int status = -1;
  const std::string out = stdout_of(status, [&] { return compare_command(p.a, p.b, 2.0); });
  EXPECT_EQ(status, kExitDone);
  EXPECT_EQ(out.rfind(line("", "dry", "wet").substr(1) + "mean flow velocity (m/s), Fig. 12\n", 0), 0u) << out;
  EXPECT_CONTAINS(out, line("  t = 4.00 s", "8.000", "4.000"));
  EXPECT_CONTAINS(out, line("front position at the end (m)", "80.000", "40.000"));
  EXPECT_CONTAINS(out, line("scattering: most isolated grains", "10", "2"));
  EXPECT_CONTAINS(out, line("  final slope b (mm/rank)", "-3.0000", "0.0000"));
  EXPECT_EQ(out.find("t = 1.00 s"), std::string::npos) << "every 2 s";
}

TEST(CompareRuns, TheConclusionsAreThoseTheRunsShow) {
  const Pair p;
  int status = -1;
  const std::string out = stdout_of(status, [&] { return compare_command(p.a, p.b, 2.0); });
  EXPECT_CONTAINS(out, "paper's conclusions, wet against dry:\n");
  EXPECT_CONTAINS(out, "  (3) slower from 4 s on: yes; scatters less: yes\n");
  EXPECT_CONTAINS(out, "  (4) smoother velocity field (rms deviation from neighbours): yes\n");
  EXPECT_CONTAINS(out, "  (1) boulders nearer the head (final slope < initial): dry yes, wet no\n");
  const Pair swapped;
  const std::string back = stdout_of(status, [&] { return compare_command(swapped.b, swapped.a, 2.0); });
  EXPECT_CONTAINS(back, "  (3) slower from 4 s on: no; scatters less: no\n");
}

TEST(CompareRuns, TheCsvInTheSecondRunsFolderHasTheVelocitiesAndFronts) {
  const Pair p;
  int status = -1;
  stdout_of(status, [&] { return compare_command(p.a, p.b, 4.0); });
  EXPECT_EQ(read_text(fs::path(p.b) / "compare_dry.csv"),
            "# debrisbox compare dry wet\n"
            "time_s,mean_flow_velocity_dry,mean_flow_velocity_wet,front_dry,front_wet\n"
            "0.0000,0,0,0,0\n"
            "4.0000,8,4,40,20\n"
            "8.0000,16,8,80,40\n");
  EXPECT_TRUE(fs::exists(fs::path(p.b) / "plots")) << "the mean velocities compared, by gnuplot";
}

TEST(CompareRuns, AFolderThatIsNotAFinishedRunExitsTwo) {
  const Pair p;
  fs::remove(fs::path(p.a) / "mean_velocity.csv");
  int status = -1;
  std::string err;
  const std::string out = stdout_of(status, [&] {
    int s = 0;
    err = stderr_of(s, [&] { return compare_command(p.a, p.b, 2.0); });
    return s;
  });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "mean_velocity.csv");
  EXPECT_CONTAINS(err, "(compare needs two finished runs of scenes with an analysis block)\n");
  EXPECT_EQ(out, "");
  write_text(fs::path(p.a) / "mean_velocity.csv", "time_s,mean_flow_velocity_m_per_s\n");
  stdout_of(status, [&] {
    int s = 0;
    err = stderr_of(s, [&] { return compare_command(p.a, p.b, 2.0); });
    return s;
  });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "mean_velocity.csv has no rows");
}

}  // namespace
}  // namespace debrisbox
