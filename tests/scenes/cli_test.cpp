// The program as a user runs it: commands, exit statuses, messages and output files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;

// 80 disks dropped into a small box: a second or two of simulated time runs in well under a second.
std::string small_box(const std::string& extra = "", const std::string& time = R"("dt": 2.5e-4, "end": 2.0)") {
  return R"({
    "name": "small_box",
    "particles": {"generator": {"region": {"min": [0, 0], "max": [6, 5]}, "count": 80,
                  "median_radius": 0.25, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.4, "seed": 3}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 8], [0, 0], [6, 0], [6, 8]]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.05}},
    "time": {)" + time + R"(, "output_interval": 0.05})" + extra + "}";
}

TEST(Cli, VersionAndHelp) {
  ScratchDir dir("version");
  const auto v = run_cli(dir, "--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("debrisbox 0."), std::string::npos);
  const auto h = run_cli(dir, "--help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--set"), std::string::npos);
  EXPECT_NE(h.out.find("check"), std::string::npos);
}

TEST(Cli, CheckPrintsWhatWillBeSimulated) {
  ScratchDir dir("check");
  const auto r = run_cli(dir, "check '" + testing::source_path("scenes/demos/settle_box.json") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* needle : {"particles: 300", "radius", "mass", "particle-particle", "particle-wall",
                             "restitution 0.05", "critical", "ratio", "water drag off", "global damping off",
                             "wall probes off", "estimated cost"}) {
    EXPECT_NE(r.out.find(needle), std::string::npos) << "missing \"" << needle << "\" in:\n" << r.out;
  }
}

TEST(Cli, RunWritesSeriesSummaryAndCheckpoints) {
  ScratchDir dir("run");
  spit(dir / "box.json", small_box(R"(, "output": {"checkpoints": [1.0]})"));
  const auto r = run_cli(dir, "box.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "") << "no progress line when stderr is not a terminal";
  const fs::path out = dir / "out/small_box";
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["program"], "debrisbox");
  EXPECT_EQ(summary["scene"]["name"], "small_box");
  EXPECT_EQ(summary["scene"]["hash"].get<std::string>().size(), 16u);
  EXPECT_EQ(summary["particles"]["count"], 80);
  EXPECT_EQ(summary["steps"], 8000);
  EXPECT_EQ(summary["watchdog"]["state"], "ok");
  EXPECT_GT(summary["process"]["particle_steps_per_s"].get<double>(), 0.0);
  EXPECT_GT(summary["process"]["real_time_factor"].get<double>(), 0.0);
  EXPECT_EQ(summary["process"]["steps"], 8000);
  EXPECT_EQ(summary["settings"]["time"]["dt"], 2.5e-4);
  const std::string series = slurp(out / "series.csv");
  EXPECT_EQ(series.rfind("# debrisbox ", 0), 0u) << "provenance line first";
  EXPECT_NE(series.find("time_s,kinetic_energy_J_per_m,mean_speed_m_per_s"), std::string::npos);
  EXPECT_NE(series.find("\n2.000000,"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "checkpoints/t1.ckpt"));
  EXPECT_TRUE(fs::exists(out / "checkpoints/final.ckpt"));
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "leftover " << e.path();
  }
}

TEST(Cli, SameSceneGivesBitIdenticalOutput) {
  ScratchDir dir("determinism");
  spit(dir / "box.json", small_box());
  ASSERT_EQ(run_cli(dir, "box.json -o a").status, 0);
  ASSERT_EQ(run_cli(dir, "box.json -o b").status, 0);
  EXPECT_EQ(slurp(dir / "a/series.csv"), slurp(dir / "b/series.csv"));
  EXPECT_EQ(slurp(dir / "a/checkpoints/final.ckpt"), slurp(dir / "b/checkpoints/final.ckpt"));
}

// Verification 7: 0 -> 2 s in one run equals 0 -> 1 s, checkpoint, 1 -> 2 s, bit for bit.
TEST(Cli, ResumedRunEqualsUninterruptedRunBitForBit) {
  ScratchDir dir("resume");
  spit(dir / "box.json", small_box(R"(, "output": {"checkpoints": [1.0]})"));
  ASSERT_EQ(run_cli(dir, "box.json -o whole").status, 0);
  ASSERT_EQ(run_cli(dir, "box.json -o first --until 1.0").status, 0);
  const auto r = run_cli(dir, "box.json -o second --resume first/checkpoints/final.ckpt");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string whole = slurp(dir / "whole/checkpoints/final.ckpt");
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(slurp(dir / "second/checkpoints/final.ckpt"), whole);
  EXPECT_EQ(slurp(dir / "second/series.csv"), slurp(dir / "whole/series.csv"));
  // The checkpoint written at 1 s inside the uninterrupted run is the one the short run ended with.
  EXPECT_EQ(slurp(dir / "whole/checkpoints/t1.ckpt"), slurp(dir / "first/checkpoints/final.ckpt"));
}

TEST(Cli, ResumeRefusesAnotherScenesCheckpoint) {
  ScratchDir dir("resume-other");
  spit(dir / "box.json", small_box());
  spit(dir / "other.json", small_box("", R"("dt": 2.0e-4, "end": 2.0)"));
  ASSERT_EQ(run_cli(dir, "other.json -o other --until 0.2").status, 0);
  const auto r = run_cli(dir, "box.json --resume other/checkpoints/final.ckpt");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a checkpoint of this scene"), std::string::npos) << r.err;
}

// Verification 6, first half: a step above the safe fraction of the critical step is refused.
TEST(Cli, TooLargeStepIsRefusedWithBothNumbers) {
  ScratchDir dir("dt");
  spit(dir / "box.json", small_box());
  const auto r = run_cli(dir, "box.json --set /time/dt=0.002");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("box.json: /time/dt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("critical"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0.002 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0.2 x the critical step"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "bad input must not leave any output";
  const auto c = run_cli(dir, "check box.json --set /time/dt=0.002");
  EXPECT_EQ(c.status, 2);
}

// Verification 6, second half: a deliberately unstable scene trips the watchdog (exit 3) and keeps
// the last good checkpoint.
TEST(Cli, UnstableSceneTripsTheWatchdog) {
  ScratchDir dir("unstable");
  // Critical step for r = 0.15 m (m = 177 kg) and Kn = 9e6 is ~8.9e-3 s (less with damping): 0.012 s is above it.
  spit(dir / "box.json", small_box("", R"("dt": 0.012, "end": 20.0, "allow_unstable_dt": true)"));
  const auto r = run_cli(dir, "box.json");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("watchdog"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle #"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reduce /time/dt"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out/small_box/checkpoints/last_good.ckpt"));
  const auto summary = nlohmann::json::parse(slurp(dir / "out/small_box/summary.json"));
  EXPECT_EQ(summary["watchdog"]["state"], "tripped");
}

TEST(Cli, BadInputNamesFilePathExpectedAndFound) {
  ScratchDir dir("bad");
  spit(dir / "box.json", small_box(R"(, "damping": {"translational": -1})"));
  const auto r = run_cli(dir, "box.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("box.json: /damping/translational: expected"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("found -1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  spit(dir / "good.json", small_box());
  const auto typo = run_cli(dir, "good.json --set /time/edn=3");
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.err.find("did you mean \"end\""), std::string::npos) << typo.err;
  const auto missing = run_cli(dir, "nothere.json");
  EXPECT_EQ(missing.status, 2);
  const auto bad_set = run_cli(dir, "good.json --set time.dt=1");
  EXPECT_EQ(bad_set.status, 2);
  EXPECT_NE(bad_set.err.find("--set"), std::string::npos) << bad_set.err;
}

TEST(Cli, ParticlesLeavingTheDomainAreRemovedAndCounted) {
  ScratchDir dir("domain");
  spit(dir / "fly.json", R"({
    "name": "fly",
    "gravity": [0, 0],
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "velocity": [10, 0]},
                           {"position": [-5, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3}},
    "domain": {"min": [-10, -10], "max": [5, 10]},
    "time": {"dt": 2.5e-4, "end": 1.0, "output_interval": 0.05}})");
  const auto r = run_cli(dir, "fly.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir / "out/fly/summary.json"));
  EXPECT_EQ(summary["particles"]["removed"], 1);
  EXPECT_EQ(summary["particles"]["alive"], 1);
}

TEST(Cli, StartFromRunsThePrerequisiteOnceThenReusesItsCachedState) {
  ScratchDir dir("start");
  spit(dir / "first.json", small_box());
  spit(dir / "second.json", R"({
    "name": "second",
    "start": {"from": "first.json", "at": 1.0},
    "geometry": {"walls": [{"name": "floor", "points": [[-20, 0], [30, 0]]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.05}},
    "time": {"dt": 2.5e-4, "end": 1.5, "output_interval": 0.05}})");
  const auto a = run_cli(dir, "second.json");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.err.find("running the prerequisite"), std::string::npos) << a.err;
  const auto b = run_cli(dir, "second.json -o again");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.err.find("reusing the cached state of small_box at t = 1 s"), std::string::npos) << b.err;
  EXPECT_EQ(slurp(dir / "again/checkpoints/final.ckpt"), slurp(dir / "out/second/checkpoints/final.ckpt"));
  const auto summary = nlohmann::json::parse(slurp(dir / "out/second/summary.json"));
  EXPECT_EQ(summary["time"]["from"], 1.0);
  EXPECT_EQ(summary["particles"]["count"], 80);
  // A start time beyond the prerequisite's own end is refused up front.
  const auto late = run_cli(dir, "second.json --set /start/at=3 --set /time/end=4");
  EXPECT_EQ(late.status, 2);
  EXPECT_NE(late.err.find("second.json: /start/at"), std::string::npos) << late.err;
  // Changing the prerequisite changes the key: it runs again.
  spit(dir / "first.json", small_box(R"(, "damping": {"translational": 10})"));
  const auto c = run_cli(dir, "second.json -o third");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.err.find("running the prerequisite"), std::string::npos) << c.err;
}

}  // namespace
}  // namespace debrisbox
