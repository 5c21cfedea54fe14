// The run loop of one scene (src/app/run/run_loop.h) on two disks dropped onto a floor, 500 steps of 0.1 ms with a
// row every 100: the stages each observer is told of and when, the stop condition, a departure, a watchdog trip,
// scheduled and interrupt checkpoints, and a loop restored from a checkpoint that ends exactly where the
// uninterrupted one does.
#include "app/run/run_loop.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/chain/scene_plan.h"
#include "app/run/interrupt.h"
#include "common/scene_error.h"
#include "model/scene_domain.h"
#include "sim/checkpoint_state.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::scene_error_of;
using test_support::TempDir;
using test_support::write_text;

// What the loop told it, and when; its state is the number of rows it has seen.
struct Recorder : Observer {
  int starts = 0, steps = 0, checkpoint_writes = 0, end_writes = 0, summaries = 0;
  std::vector<double> row_times;
  std::int64_t rows_before = 0;  // restored

  std::string name() const override { return "recorder"; }
  bool every_step() const override { return true; }
  void on_start(const Simulation&) override { ++starts; }
  void on_step(const Simulation&) override { ++steps; }
  void on_row(const Simulation& sim) override { row_times.push_back(sim.time()); }
  void write_files(const Simulation&, Stage stage) override { ++(stage == Stage::end ? end_writes : checkpoint_writes); }
  void summarise(const Simulation&, nlohmann::json& summary, nlohmann::json&) const override {
    summary["recorder"] = rows_before + static_cast<std::int64_t>(row_times.size());
  }
  void save(BinaryWriter& out) const override { out.u64(static_cast<std::uint64_t>(rows_before + row_times.size())); }
  void restore(BinaryReader& in) override { rows_before = static_cast<std::int64_t>(in.u64()); }
};

// The scene's plan, its simulation and a loop to its /time/end, checkpoints in `out`.
struct DropRun {
  ScenePlan plan;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<RunLoop> loop;
  Recorder* recorder = nullptr;

  DropRun(const TempDir& dir, const std::string& extra, const fs::path& out) {
    write_text(dir / "drop.json", R"({
      "particles": {"list": [{"position": [0, 0.5], "radius": 0.1}, {"position": [1, 0.3], "radius": 0.1}]},
      "geometry": {"walls": [{"name": "floor", "points": [[-3, 0], [3, 0]]}]},
      "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                  "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
      "time": {"dt": 1e-4, "end": 0.05, "output_interval": 0.01})" + extra + "}");
    plan = plan_scene((dir / "drop.json").string(), {});
    sim = make_simulation(plan.scene(), plan.root_state);
    make_loop(out);
  }
  void make_loop(const fs::path& out) {
    const Scene& s = plan.scene();
    loop = std::make_unique<RunLoop>(*sim, s, plan.hash(), scene_domain(s, plan.root_state), plan.limits.back().critical,
                                     500, out, 0.0);
    auto r = std::make_unique<Recorder>();
    recorder = r.get();
    loop->add(std::move(r));
  }
};

TEST(RunLoop, AFreshRunTellsTheObserversOfEveryStageInOrder) {
  TempDir dir("run_loop");
  DropRun run(dir, "", dir / "out");
  const RunResult result = run.loop->run(true);
  EXPECT_EQ(result.end, RunResult::End::end_time);
  EXPECT_EQ(result.steps, 500);
  EXPECT_EQ(result.particle_steps, 1000.0) << "two disks, 500 steps";
  EXPECT_FALSE(result.trip);
  EXPECT_EQ(run.sim->steps(), 500);
  const Recorder& r = *run.recorder;
  EXPECT_EQ(r.starts, 1);
  EXPECT_EQ(r.steps, 500);
  ASSERT_EQ(r.row_times.size(), 6u) << "step 0's row, then every 100 steps";
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(r.row_times[k], 0.01 * static_cast<double>(k), 1e-12);
  EXPECT_EQ(r.end_writes, 0) << "finish() writes the final files";
  nlohmann::json summary, process;
  run.loop->finish(summary, process);
  EXPECT_EQ(r.end_writes, 1);
  EXPECT_EQ(summary["recorder"], 6);
  ASSERT_TRUE(run.loop->last_good());
  EXPECT_EQ(run.loop->last_good()->steps, 500) << "the state at the last row";
  EXPECT_FALSE(fs::exists(dir / "out" / "checkpoints")) << "none scheduled, no rolling one";
}

TEST(RunLoop, TheStopConditionEndsTheRunAtTheFirstRowItHolds) {
  TempDir dir("run_loop");
  DropRun run(dir, R"(, "stop": {"kinetic_energy_per_particle": 1e9, "after": 0.02})", dir / "out");
  const RunResult result = run.loop->run(true);
  EXPECT_EQ(result.end, RunResult::End::stop_condition);
  EXPECT_EQ(result.steps, 200) << "the row at 0.02 s";
  EXPECT_EQ(run.recorder->row_times.size(), 3u);
}

TEST(RunLoop, ADiskLeavingTheDomainIsRecordedAndRemoved) {
  TempDir dir("run_loop");
  DropRun run(dir, R"(, "domain": {"min": [-3, -1], "max": [0.9, 3]})", dir / "out");  // the second disk is outside
  const RunResult result = run.loop->run(true);
  EXPECT_FALSE(result.trip);
  ASSERT_EQ(run.loop->departures().list().size(), 1u);
  EXPECT_EQ(run.loop->departures().list()[0].particle, 1);
  EXPECT_EQ(run.loop->departures().list()[0].time, 0.0) << "found at the first look";
  EXPECT_EQ(run.sim->alive_count(), 1);
  EXPECT_EQ(result.particle_steps, 500.0) << "one disk stepped";
}

TEST(RunLoop, AWatchdogTripStopsTheRunAtTheStepThatSawIt) {
  TempDir dir("run_loop");
  DropRun run(dir, "", dir / "out");
  ParticleState s = run.plan.root_state;
  s.vy[0] = -50.0;  // five times what the floor stops within 0.8 of a radius: deep in it within 0.01 s
  run.sim = make_simulation(run.plan.scene(), s);
  run.make_loop(dir / "out");
  const RunResult result = run.loop->run(true);
  EXPECT_EQ(result.end, RunResult::End::watchdog);
  ASSERT_TRUE(result.trip);
  EXPECT_EQ(result.trip->reason, "overlap");
  EXPECT_EQ(result.trip->particle, 0);
  EXPECT_GT(result.steps, 80) << "it reaches the floor after 0.008 s";
  EXPECT_LT(result.steps, 100);
  EXPECT_EQ(run.sim->steps(), result.steps) << "no step after the one that saw it";
  EXPECT_EQ(run.recorder->row_times.size(), 1u) << "the start's row only";
  ASSERT_TRUE(run.loop->last_good());
  EXPECT_EQ(run.loop->last_good()->steps, 0);
}

TEST(RunLoop, AStartStateTheWatchdogRefusesIsStoppedBeforeAnyRow) {
  TempDir dir("run_loop");
  DropRun run(dir, "", dir / "out");
  ParticleState s = run.plan.root_state;
  s.y[0] = 0.01;  // 90 % of its radius into the floor
  run.sim = make_simulation(run.plan.scene(), s);
  run.make_loop(dir / "out");
  const RunResult result = run.loop->run(true);
  ASSERT_TRUE(result.trip);
  EXPECT_EQ(result.trip->reason, "overlap");
  EXPECT_EQ(result.steps, 0);
  EXPECT_TRUE(run.recorder->row_times.empty());
  EXPECT_EQ(run.recorder->starts, 0);
}

TEST(RunLoop, AScheduledCheckpointHoldsTheSimulationTheLoopAndEveryObserver) {
  TempDir dir("run_loop");
  DropRun run(dir, R"(, "output": {"checkpoints": [0.02]})", dir / "out");
  run.loop->run(true);
  const fs::path file = dir / "out" / "checkpoints" / "t0.02.ckpt";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(run.recorder->checkpoint_writes, 1) << "the observers' files first";
  const Checkpoint c = read_checkpoint(file);
  EXPECT_EQ(c.steps, 200);
  EXPECT_EQ(c.scene_hash, run.plan.hash());
  for (const char* name : {"run", "energy", "recorder"}) EXPECT_NE(c.observer(name), nullptr) << name;
}

TEST(RunLoop, ASignalWritesTheRollingCheckpointAndStops) {
  TempDir dir("run_loop");
  DropRun run(dir, "", dir / "out");
  RunResult result;
  {
    const InterruptGuard guard;
    std::raise(SIGTERM);
    result = run.loop->run(true);
  }
  { const InterruptGuard reset; }  // the signal noted, cleared for the tests after this one
  EXPECT_EQ(interrupt_signal(), 0);
  EXPECT_EQ(result.end, RunResult::End::interrupted);
  EXPECT_EQ(result.signal, SIGTERM);
  EXPECT_EQ(result.steps, 1) << "after the step in progress";
  EXPECT_EQ(read_checkpoint(CheckpointPolicy::rolling_file(dir / "out" / "checkpoints")).steps, 1);
}

TEST(RunLoop, ALoopRestoredFromACheckpointEndsWhereTheWholeRunDoes) {
  TempDir dir("run_loop");
  DropRun whole(dir, "", dir / "whole");
  whole.loop->run(true);
  DropRun first(dir, R"(, "output": {"checkpoints": [0.02]})", dir / "first");
  first.loop->run(true);
  const Checkpoint c = read_checkpoint(dir / "first" / "checkpoints" / "t0.02.ckpt");
  DropRun resumed(dir, R"(, "output": {"checkpoints": [0.02]})", dir / "resumed");
  resumed.sim = make_simulation(resumed.plan.scene(), checkpoint_state(c, 2500), c.time_origin, c.steps);
  resumed.sim->restore_history(c.pairs, c.walls);
  resumed.sim->restore_step_velocity(c.vx_step, c.vy_step, c.omega_step);
  resumed.make_loop(dir / "resumed");
  resumed.loop->restore(c, "t0.02.ckpt");
  const RunResult result = resumed.loop->run(false);
  EXPECT_EQ(result.steps, 300);
  EXPECT_EQ(resumed.recorder->starts, 0) << "not a fresh run";
  EXPECT_EQ(resumed.recorder->rows_before, 3);
  EXPECT_EQ(resumed.recorder->row_times.size(), 3u) << "0.03, 0.04, 0.05 s";
  EXPECT_EQ(resumed.sim->state().y, whole.sim->state().y);
  EXPECT_EQ(resumed.sim->state().vy, whole.sim->state().vy);
  EXPECT_EQ(resumed.sim->ledger().normal_damping, whole.sim->ledger().normal_damping) << "the ledger restored";
  EXPECT_FALSE(fs::exists(dir / "resumed" / "checkpoints" / "t0.02.ckpt")) << "not written again";
}

TEST(RunLoop, AnObserversMissingStateIsRefusedNamingTheCheckpoint) {
  TempDir dir("run_loop");
  DropRun run(dir, "", dir / "out");
  Checkpoint c = run.loop->capture();
  c.observers.erase(std::remove_if(c.observers.begin(), c.observers.end(),
                                   [](const ObserverState& o) { return o.name == "recorder"; }),
                    c.observers.end());
  const SceneError e = scene_error_of([&] { run.loop->restore(c, "old.ckpt"); });
  EXPECT_EQ(e.file(), "old.ckpt");
  EXPECT_EQ(e.json_path(), "--resume");
  EXPECT_EQ(e.expected(), "a checkpoint holding the state of \"recorder\"");
  EXPECT_EQ(e.found(), "none (the run that wrote it had no recorder)");
  Checkpoint trailing = run.loop->capture();
  for (ObserverState& o : trailing.observers) {
    if (o.name == "recorder") o.bytes += "x";
  }
  EXPECT_EQ(scene_error_of([&] { run.loop->restore(trailing, "old.ckpt"); }).found(), "trailing bytes");
}

}  // namespace
}  // namespace debrisbox
