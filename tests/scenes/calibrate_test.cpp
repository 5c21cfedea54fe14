// `debrisbox calibrate` as a user runs it, on the restitution ladder (a fifth of a second per run): it finds the
// restitution whose bounce ratio is a given one, which the closed form of the clipped spring-dashpot knows; a
// campaign killed after its first round continues with --resume, running only what had not finished, and ends where
// the uninterrupted one does; and bad specs and folders are refused with exit 2 before any run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_fixture.h"
#include "model/contact_law.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
using testing::source_path;
using testing::spit;
namespace fs = std::filesystem;

// The ladder's sixth disk, of the default class, bounces to e_clip(e)^2 of its drop (docs/demos/restitution_ladder.md):
// the spec asks for a ratio of 0.25 by the class's wall restitution.
std::string ladder_spec(const std::string& extra = "") {
  return R"({"name": "bounce", "scenes": [")" + source_path("scenes/demos/restitution_ladder.json") + R"("],
    "parameters": [{"name": "e", "set": ["/contact/particle_wall/restitution"], "range": [0.2, 0.9]}],
    "targets": [{"name": "ratio", "path": "lesson.measured.disks.5.ratio", "value": 0.25, "tolerance": 0.003}],
    "search": {"start": 5, "rounds": 2, "per_round": 5, "seed": 3})" + extra + "}";
}

// The e whose clipped restitution squared is `ratio` (bisection: e_clip grows with e).
double closed_form_restitution(double ratio) {
  double lo = 0.01, hi = 0.99;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (clipped_restitution(mid) * clipped_restitution(mid) < ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string points_rows(const fs::path& csv) {
  std::string rows, text = slurp(csv);
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') rows += line + "\n";
  }
  return rows;
}

TEST(Calibrate, FindsTheRestitutionOfAGivenBounceRatio) {
  ScratchDir dir("calibrate-ladder");
  spit(dir / "bounce.json", ladder_spec());
  const auto r = run_cli(dir, "calibrate bounce.json -o cal");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json best = nlohmann::json::parse(slurp(dir / "cal/best.json"));
  const double e = best["best"]["parameters"]["e"].get<double>(), expected = closed_form_restitution(0.25);
  std::printf("calibrate: e = %.5f, closed form %.5f, ratio %.5f\n", e, expected,
              best["best"]["targets"]["ratio"]["mean"].get<double>());
  EXPECT_TRUE(best["best"]["targets"]["ratio"]["met"].get<bool>());
  // The target's band, 0.25 +- 0.003, is +-0.004 in e (d ratio / d e = 0.75 here); the run's own error is 0.1 %.
  EXPECT_NEAR(e, expected, 0.005);
  EXPECT_TRUE(best["campaign"]["complete"].get<bool>());
  EXPECT_EQ(best["campaign"]["runs"].get<int>(), 15);
  EXPECT_TRUE(fs::exists(dir / "cal/plots/target_ratio_vs_e.png"));
  EXPECT_NE(r.out.find("meets 1 of 1 targets"), std::string::npos) << r.out;
  // The best point's scene, ready to run, bounces as the campaign said.
  const auto again = run_cli(dir, "cal/best/restitution_ladder.json -o again -q --no-render");
  ASSERT_EQ(again.status, 0) << again.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "again/summary.json"));
  EXPECT_DOUBLE_EQ(summary["lesson"]["measured"]["disks"][5]["ratio"].get<double>(),
                   best["best"]["targets"]["ratio"]["mean"].get<double>());
}

std::map<std::string, std::int64_t> summary_times(const fs::path& round) {
  std::map<std::string, std::int64_t> times;
  for (const auto& entry : fs::recursive_directory_iterator(round)) {
    if (entry.path().filename() != "summary.json") continue;
    struct stat st {};
    stat(entry.path().c_str(), &st);
    times[entry.path().string()] = st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
  }
  return times;
}

TEST(Calibrate, AKilledCampaignContinuesWithResumeAndEndsAsAnUninterruptedOne) {
  ScratchDir dir("calibrate-resume");
  spit(dir / "bounce.json", ladder_spec());
  ASSERT_EQ(run_cli(dir, "calibrate bounce.json -o whole -q --no-render --jobs 1").status, 0);
  const pid_t pid = testing::spawn_cli(dir, "calibrate bounce.json -o cut -q --no-render --jobs 1");
  // Stopped once its first round is in points.csv (written after each round).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(dir / "cut/points.csv") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGTERM);
  const int status = testing::wait_cli(pid);
  EXPECT_TRUE(status == 143 || status == 0) << status;  // 0: it finished before the signal came
  const auto before = summary_times(dir / "cut/round-0");
  ASSERT_EQ(before.size(), 5u);
  const auto refused = run_cli(dir, "calibrate bounce.json -o cut -q --no-render");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("or --resume to continue the one in it"), std::string::npos) << refused.err;
  const auto resumed = run_cli(dir, "calibrate bounce.json -o cut -q --no-render --jobs 1 --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(summary_times(dir / "cut/round-0"), before) << "the first round's runs were not run again";
  EXPECT_EQ(points_rows(dir / "cut/points.csv"), points_rows(dir / "whole/points.csv"));
  // Another spec in the same folder is refused.
  spit(dir / "other.json", ladder_spec(R"(, "seeds": 1)"));
  const auto other = run_cli(dir, "calibrate other.json -o cut -q --resume");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("the spec the campaign in cut was started with"), std::string::npos) << other.err;
}

TEST(Calibrate, BadSpecsAreRefusedBeforeAnyRun) {
  ScratchDir dir("calibrate-refused");
  const std::string ladder = source_path("scenes/demos/restitution_ladder.json");
  const std::string head = R"({"name": "bad", "scenes": [")" + ladder + R"("], )";
  const std::string target = R"("targets": [{"name": "r", "path": "final.mean_speed", "below": 1}])";
  const std::pair<std::string, std::string> cases[] = {
      {head + R"("parameters": [{"name": "e", "set": ["/contact/particle_wall/restitution"], "range": [0.5, 1.5]}], )" + target + "}",
       "/contact/particle_wall/restitution"},
      {head + R"("parameters": [{"name": "e", "set": ["compaction:/time/dt"], "range": [1e-6, 2e-6]}], )" + target + "}",
       "bad.json: /parameters/0: expected pointers whose SCENE: is a scene of the chains run (restitution_ladder)"},
      {head + R"("parameters": [{"name": "e", "set": ["/time/dt"], "range": [1e-6, 2e-6]},
                                {"name": "f", "set": ["/time/dt"], "range": [1e-6, 2e-6]}], )" + target + "}",
       "bad.json: /parameters/1: expected each value of a scene set by one parameter"},
      {head + R"("parameters": [{"name": "e", "set": ["/time/dt"], "range": [1e-6, 2e-6]}],
                 "targets": [{"name": "r", "scene": "deposition", "path": "a", "value": 1}]})",
       "bad.json: /targets/0/scene: expected one of the spec's scenes (restitution_ladder)"},
  };
  for (const auto& [spec, message] : cases) {
    spit(dir / "bad.json", spec);
    const auto r = run_cli(dir, "calibrate bad.json -o cal -q");
    EXPECT_EQ(r.status, 2) << spec << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << spec << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "cal/points.csv")) << spec;
  }
  EXPECT_EQ(run_cli(dir, "calibrate none.json -q").status, 2);
}

TEST(Calibrate, ATargetNoRunWritesStopsTheCampaignAfterItsFirstRound) {
  ScratchDir dir("calibrate-missing");
  const std::string spec = R"({"name": "bad", "scenes": [")" + source_path("scenes/demos/restitution_ladder.json") + R"("],
    "parameters": [{"name": "e", "set": ["/contact/particle_wall/restitution"], "range": [0.2, 0.9]}],
    "targets": [{"name": "ratio", "path": "lesson.measured.disk.5.ratio", "value": 0.25, "tolerance": 0.003}],
    "search": {"start": 2, "rounds": 3}})";
  spit(dir / "bad.json", spec);
  const auto r = run_cli(dir, "calibrate bad.json -o cal -q");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("bad.json: /targets/0/path: expected a number the summary.json of restitution_ladder's runs has, "
                       "found \"lesson.measured.disk.5.ratio\" in none of the 2 runs of the first round (lesson.measured has "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("disks"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "cal/round-1")) << "no round after the first";
}

}  // namespace
}  // namespace debrisbox
