// When a run writes checkpoints (src/app/run/checkpoint_policy.h): the scene's scheduled times map to steps
// (relative to the run's time origin, only those after its first step and up to its end), the rolling
// auto.ckpt comes only on steps that are multiples of 64 once its interval has passed, and a signal makes
// any step due with the rolling file.
#include "app/run/checkpoint_policy.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <vector>

#include "app/run/interrupt.h"

namespace debrisbox {
namespace fs = std::filesystem;
namespace {

Scene scene_with_checkpoints(std::vector<double> times) {
  Scene s;
  s.time.dt = 1e-3;
  s.time.end = 1.0;
  s.output.checkpoints = std::move(times);
  return s;
}

// The steps in (first, last] at which the policy is due, taking each.
std::vector<std::int64_t> due_steps(CheckpointPolicy& p, std::int64_t first, std::int64_t last,
                                    std::vector<fs::path>* files = nullptr) {
  std::vector<std::int64_t> out;
  for (std::int64_t k = first + 1; k <= last; ++k) {
    if (!p.due(k)) continue;
    out.push_back(k);
    const CheckpointPolicy::Due d = p.take(k);
    EXPECT_EQ(d.signal, 0);
    if (files) files->insert(files->end(), d.files.begin(), d.files.end());
  }
  return out;
}

TEST(CheckpointPolicy, FileNamesAreTheTimeInShortestForm) {
  EXPECT_EQ(checkpoint_file_name(6.5), "t6.5.ckpt");
  EXPECT_EQ(checkpoint_file_name(0.1), "t0.1.ckpt");
  EXPECT_EQ(checkpoint_file_name(12.0), "t12.ckpt");
  EXPECT_EQ(checkpoint_file_name(0.0001), "t0.0001.ckpt");
  EXPECT_EQ(CheckpointPolicy::rolling_file("run/checkpoints"), fs::path("run/checkpoints/auto.ckpt"));
}

TEST(CheckpointPolicy, ScheduledTimesBecomeStepsWithoutASignal) {
  ASSERT_EQ(interrupt_signal(), 0);
  const fs::path dir = "out/run/checkpoints";
  CheckpointPolicy p(scene_with_checkpoints({0.1, 0.25, 0.7}), dir, 0.0, 0, 1000, 0.0);
  EXPECT_EQ(p.dir(), dir);
  std::vector<fs::path> files;
  EXPECT_EQ(due_steps(p, 0, 1000, &files), (std::vector<std::int64_t>{100, 250, 700}));
  EXPECT_EQ(files, (std::vector<fs::path>{dir / "t0.1.ckpt", dir / "t0.25.ckpt", dir / "t0.7.ckpt"}));
}

TEST(CheckpointPolicy, AResumedRunSkipsWhatItResumedFrom) {
  // Resumed at step 250 (the t0.25 checkpoint): only the later one is written again.
  CheckpointPolicy p(scene_with_checkpoints({0.1, 0.25, 0.7}), "c", 0.0, 250, 1000, 0.0);
  EXPECT_EQ(due_steps(p, 250, 1000), (std::vector<std::int64_t>{700}));
}

TEST(CheckpointPolicy, StepsCountFromTheTimeOriginAndStopAtTheEnd) {
  // A chained scene whose clock starts at 0.5 s: t = 0.7 is step 200 of this run; t = 0.95 is beyond
  // its last step 400 when it ends at 0.9 s.
  CheckpointPolicy p(scene_with_checkpoints({0.6, 0.7, 0.95}), "c", 0.5, 0, 400, 0.0);
  std::vector<fs::path> files;
  EXPECT_EQ(due_steps(p, 0, 1000, &files), (std::vector<std::int64_t>{100, 200}));
  EXPECT_EQ(files, (std::vector<fs::path>{fs::path("c") / "t0.6.ckpt", fs::path("c") / "t0.7.ckpt"}));
  // Times that are not a whole number of steps round to the nearest one: 0.1234 s -> step 123.
  CheckpointPolicy q(scene_with_checkpoints({0.1234, 0.1236}), "c", 0.0, 0, 1000, 0.0);
  EXPECT_EQ(due_steps(q, 0, 1000), (std::vector<std::int64_t>{123, 124}));
}

TEST(CheckpointPolicy, RollingCheckpointOnlyOnMultiplesOf64AfterItsInterval) {
  // No rolling checkpoint when switched off, nor before its interval has passed.
  CheckpointPolicy off(scene_with_checkpoints({}), "c", 0.0, 0, 1000, 0.0);
  EXPECT_TRUE(due_steps(off, 0, 1000).empty());
  CheckpointPolicy hourly(scene_with_checkpoints({}), "c", 0.0, 0, 1000, 3600.0);
  EXPECT_TRUE(due_steps(hourly, 0, 1000).empty());

  // An interval of a microsecond: wait until it has surely passed, then every multiple of 64 is due,
  // nothing between. Each take() restarts the interval, so wait again before the next one.
  CheckpointPolicy p(scene_with_checkpoints({0.2}), "c", 0.0, 0, 1000, 1e-6);
  const auto wait = [] {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
    while (std::chrono::steady_clock::now() < until) {
    }
  };
  std::vector<std::int64_t> due;
  std::vector<fs::path> files;
  for (std::int64_t k = 1; k <= 300; ++k) {
    wait();
    if (!p.due(k)) continue;
    due.push_back(k);
    const CheckpointPolicy::Due d = p.take(k);
    EXPECT_EQ(d.signal, 0);
    files.insert(files.end(), d.files.begin(), d.files.end());
  }
  EXPECT_EQ(due, (std::vector<std::int64_t>{64, 128, 192, 200, 256}));
  const fs::path a = CheckpointPolicy::rolling_file("c");
  EXPECT_EQ(files, (std::vector<fs::path>{a, a, a, fs::path("c") / "t0.2.ckpt", a}));
}

TEST(CheckpointPolicy, ASignalMakesAnyStepDueWithTheRollingFile) {
  CheckpointPolicy p(scene_with_checkpoints({0.1}), "c", 0.0, 0, 1000, 0.0);
  EXPECT_FALSE(p.due(37));
  {
    InterruptGuard guard;
    ASSERT_EQ(std::raise(SIGTERM), 0);
    ASSERT_EQ(interrupt_signal(), SIGTERM);
    EXPECT_TRUE(p.due(37));
    const CheckpointPolicy::Due d = p.take(37);
    EXPECT_EQ(d.signal, SIGTERM);
    EXPECT_EQ(d.files, std::vector<fs::path>{CheckpointPolicy::rolling_file("c")});
    // At a scheduled step both files are due.
    const CheckpointPolicy::Due both = p.take(100);
    EXPECT_EQ(both.files, (std::vector<fs::path>{fs::path("c") / "t0.1.ckpt", CheckpointPolicy::rolling_file("c")}));
  }
  { InterruptGuard reset; }  // a new guard clears the noted signal, for the tests that follow
  EXPECT_EQ(interrupt_signal(), 0);
}

}  // namespace
}  // namespace debrisbox
