// `debrisbox SCENE.json` as one call (src/app/run/run_scene.h) on tiny scenes written into a temporary folder: two
// disks dropped onto a floor for 500 steps. What a finished run leaves (summary.json, series.csv, final.ckpt), the
// exit status of each ending (done, refused, watchdog), --until, a resume that writes the uninterrupted run's
// series byte for byte, and a chained scene whose prerequisite is run into the cache once and then reused.
#include "app/run/run_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "app/chain/scene_plan.h"
#include "app/exit_status.h"
#include "io/states/checkpoint.h"
#include "unit/support/csv_rows.h"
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

std::string drop_scene(const std::string& extra = "", const std::string& velocity = "[0, 0]") {
  return R"({"particles": {"list": [{"position": [0, 0.5], "radius": 0.1, "velocity": )" + velocity + R"(},
                                    {"position": [1, 0.3], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-3, 0], [3, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 0.05, "output_interval": 0.01})" + extra + "}";
}

RunOptions options(const TempDir& dir, const std::string& scene, const std::string& out = "out") {
  RunOptions o;
  o.scene_file = (dir / scene).string();
  o.output_dir = (dir / out).string();
  o.cache_dir = (dir / "cache").string();
  o.quiet = true;
  o.no_render = true;
  return o;
}

nlohmann::json summary(const fs::path& run) { return nlohmann::json::parse(read_text(run / "summary.json")); }

TEST(RunScene, AFinishedRunLeavesItsSummarySeriesAndFinalCheckpoint) {
  TempDir dir("run_scene");
  write_text(dir / "drop.json", drop_scene());
  RunOptions o = options(dir, "drop.json");
  o.overrides = {parse_override("/description=dropped")};
  EXPECT_EQ(run_command(o), kExitDone);
  const nlohmann::json s = summary(dir / "out");
  EXPECT_EQ(s["program"], "debrisbox");
  EXPECT_EQ(s["scene"]["name"], "drop");
  EXPECT_EQ(s["scene"]["hash"], plan_scene(o.scene_file, o.overrides).hash());
  EXPECT_EQ(s["scene"]["overrides"], nlohmann::json::array({"/description=dropped"}));
  EXPECT_EQ(s["settings"]["description"], "dropped") << "the settings actually used";
  EXPECT_EQ(s["particles"]["count"], 2);
  EXPECT_EQ(s["particles"]["alive"], 2);
  EXPECT_EQ(s["particles"]["departures"]["count"], 0);
  EXPECT_EQ(s["steps"], 500);
  EXPECT_NEAR(s["time"]["to"].get<double>(), 0.05, 1e-15);
  EXPECT_EQ(s["time"]["dt"], 1e-4);
  EXPECT_NEAR(s["time"]["dt_ratio"].get<double>(), 1e-4 / s["time"]["critical_dt"].get<double>(), 1e-15);
  EXPECT_EQ(s["stopped_by"], "end time");
  EXPECT_EQ(s["watchdog"]["state"], "ok");
  EXPECT_EQ(s["terms"], nlohmann::json::parse(R"({"water_drag": false, "global_damping": false, "wall_probes": false})"));
  EXPECT_EQ(s["process"]["steps"], 500);
  EXPECT_TRUE(s.contains("energy") && s.contains("final")) << "the series' part";
  EXPECT_EQ(read_checkpoint(dir / "out" / "checkpoints" / "final.ckpt").steps, 500);
  EXPECT_FALSE(fs::exists(dir / "out" / "checkpoints" / "auto.ckpt"));
  const auto series = test_support::csv_rows(read_text(dir / "out" / "series.csv"));
  EXPECT_EQ(series.rows.size(), 6u) << "t = 0, 0.01, ..., 0.05 s";
  EXPECT_EQ(series.comments.at(0).rfind("debrisbox ", 0), 0u) << "the provenance line";
}

TEST(RunScene, WithoutQuietTheClosingLineSaysWhatWasRun) {
  TempDir dir("run_scene");
  write_text(dir / "drop.json", drop_scene());
  RunOptions o = options(dir, "drop.json");
  o.quiet = false;
  int status = -1;
  const std::string out = stdout_of(status, [&] { return run_command(o); });
  EXPECT_EQ(status, kExitDone);
  EXPECT_EQ(out.rfind("drop: 500 steps to t = 0.05 s, 2 particles (0 removed), ", 0), 0u) << out;
  EXPECT_CONTAINS(out, "-> " + (dir / "out").string() + "\n");
  EXPECT_CONTAINS(out, "energy residual ");
}

TEST(RunScene, UntilEndsTheRunEarlierAndMustBeAfterTheStart) {
  TempDir dir("run_scene");
  write_text(dir / "drop.json", drop_scene());
  RunOptions o = options(dir, "drop.json");
  o.until = 0.02;
  EXPECT_EQ(run_command(o), kExitDone);
  EXPECT_EQ(summary(dir / "out")["steps"], 200);
  o.until = 0.0;
  int status = -1;
  const std::string err = stderr_of(status, [&] { return run_command(o); });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "error: " + o.scene_file + ": --until: expected a time after the start (0 s), found 0 s");
}

TEST(RunScene, ASceneThatCannotBeLoadedIsRefusedWithExitTwo) {
  TempDir dir("run_scene");
  write_text(dir / "bad.json", drop_scene(R"(, "watchdog": {"check_every": 0})"));
  int status = -1;
  const std::string err = stderr_of(status, [&] { return run_command(options(dir, "bad.json")); });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "error: " + (dir / "bad.json").string() + ": /watchdog/check_every: expected ");
  EXPECT_FALSE(fs::exists(dir / "out")) << "refused before any work";
}

TEST(RunScene, AWatchdogTripExitsThreeKeepingTheLastGoodState) {
  TempDir dir("run_scene");
  write_text(dir / "fast.json", drop_scene("", "[0, -50]"));
  int status = -1;
  const std::string err = stderr_of(status, [&] { return run_command(options(dir, "fast.json")); });
  EXPECT_EQ(status, kExitWatchdog);
  const nlohmann::json s = summary(dir / "out");
  EXPECT_EQ(s["stopped_by"], "watchdog");
  EXPECT_EQ(s["watchdog"]["state"], "tripped");
  EXPECT_EQ(s["watchdog"]["reason"], "overlap");
  EXPECT_EQ(s["watchdog"]["particle"], 0);
  const fs::path last_good = dir / "out" / "checkpoints" / "last_good.ckpt";
  EXPECT_EQ(s["watchdog"]["last_good_checkpoint"], last_good.string());
  EXPECT_EQ(read_checkpoint(last_good).steps, 0) << "the start's row, the last the watchdog passed";
  EXPECT_FALSE(fs::exists(dir / "out" / "checkpoints" / "final.ckpt"));
  EXPECT_CONTAINS(err, "last good state (t = 0 s): " + last_good.string());
}

TEST(RunScene, AResumedRunWritesTheUninterruptedRunsSeriesByteForByte) {
  TempDir dir("run_scene");
  write_text(dir / "drop.json", drop_scene(R"(, "output": {"checkpoints": [0.02]})"));
  ASSERT_EQ(run_command(options(dir, "drop.json", "whole")), kExitDone);
  RunOptions o = options(dir, "drop.json", "resumed");
  o.resume = (dir / "whole" / "checkpoints" / "t0.02.ckpt").string();
  ASSERT_EQ(run_command(o), kExitDone);
  EXPECT_EQ(read_text(dir / "resumed" / "series.csv"), read_text(dir / "whole" / "series.csv"));
  const nlohmann::json a = summary(dir / "whole"), b = summary(dir / "resumed");
  EXPECT_EQ(b["process"]["steps"], 300) << "this process did the last 300";
  EXPECT_EQ(b["process"]["resumed_from"]["checkpoint"], o.resume);
  for (const char* key : {"final", "energy", "particles", "steps", "time", "scene"}) EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_TRUE(fs::exists(dir / "resumed" / "checkpoints" / "t0.02.ckpt")) << "taken along from the other folder";
}

// root.json drops the disks for 0.02 s; next.json continues its end to 0.04 s with its own clock unless `clock`.
void write_chain(const TempDir& dir, const std::string& clock = "") {
  std::string root = drop_scene();
  root.replace(root.find("\"end\": 0.05"), 11, "\"end\": 0.02");
  write_text(dir / "root.json", root);
  std::string next = drop_scene();
  next.replace(next.find("\"particles\": {\"list\""), 0, R"("start": {"from": "root.json", "at": "end")" + clock + "}, ");
  next.replace(next.find("\"end\": 0.05"), 11, "\"end\": 0.04");
  next.erase(next.find("\"particles\""), next.find("\"geometry\"") - next.find("\"particles\""));
  write_text(dir / "next.json", next);
}

TEST(RunScene, APrerequisiteIsRunIntoTheCacheOnceAndThenReused) {
  TempDir dir("run_scene");
  write_chain(dir);
  RunOptions o = options(dir, "next.json");
  o.quiet = false;
  const auto run = [&] {
    ::testing::internal::CaptureStdout();
    const int s = run_command(o);
    ::testing::internal::GetCapturedStdout();  // the closing line: not this test's subject
    return s;
  };
  int status = -1;
  std::string err = stderr_of(status, run);
  EXPECT_CONTAINS(err, "running the prerequisite " + (dir / "root.json").string() + " to its end");
  const ScenePlan plan = plan_scene(o.scene_file, {});
  const fs::path cached = dir / "cache" / ("root-" + plan.hashes[0] + "-end.ckpt");
  EXPECT_EQ(read_checkpoint(cached).steps, 200);
  const nlohmann::json s = summary(dir / "out");
  EXPECT_EQ(s["scene"]["start"]["from"], "root.json");
  EXPECT_NEAR(s["time"]["from"].get<double>(), 0.02, 1e-15) << "the prerequisite's clock";
  EXPECT_NEAR(s["time"]["to"].get<double>(), 0.04, 1e-15);
  EXPECT_EQ(s["steps"], 200);
  err = stderr_of(status, run);
  EXPECT_EQ(status, kExitDone);
  EXPECT_CONTAINS(err, "reusing the cached state of root at t = 0.02 s (" + cached.string() + ")");
}

TEST(RunScene, TheStartOfAChainedSceneIsItsPrerequisitesStateOnItsOwnClock) {
  TempDir dir("run_scene");
  write_chain(dir, R"(, "clock": 0.01)");
  const ScenePlan plan = plan_scene((dir / "next.json").string(), {});
  int status = kExitDone;
  const std::optional<SceneStart> start = scene_start(plan, (dir / "cache").string(), true, status);
  ASSERT_TRUE(start);
  EXPECT_EQ(status, kExitDone);
  EXPECT_EQ(start->time_origin, 0.01);
  const Checkpoint end = read_checkpoint(dir / "cache" / ("root-" + plan.hashes[0] + "-end.ckpt"));
  EXPECT_EQ(start->particles.y, end.y) << "the root's disks where the root left them";
  EXPECT_NE(start->particles.y, plan.root_state.y);
  const ScenePlan root = plan_scene((dir / "root.json").string(), {});
  const std::optional<SceneStart> own = scene_start(root, (dir / "cache").string(), true, status);
  ASSERT_TRUE(own);
  EXPECT_EQ(own->particles.y, root.root_state.y) << "a root starts from its own particles";
  EXPECT_EQ(own->time_origin, 0.0);
}

}  // namespace
}  // namespace debrisbox
