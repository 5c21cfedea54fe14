// `debrisbox sweep` (src/app/sweep/sweep_command.h): every refusal before any run starts (exit 2: no such scene,
// a malformed or empty --set, a prefix naming no scene of the chain, --jobs or --seeds below 1, --seeds for a scene
// without a generator, a folder in use), and what it does with runs that fail: here every run is the test binary,
// which unit/support/sweep_child_guard.h ends at once with a known error, so each row has its exit status and
// message in sweep.csv, each run its log.txt, and the sweep exits 1. (Successful runs: tests/scenes/sweep_test.cpp,
// with the real program.)
#include "app/sweep/sweep_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "app/exit_status.h"
#include "app/run/output_folder.h"
#include "unit/support/expect.h"
#include "unit/support/sweep_child_guard.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::read_text;
using test_support::stderr_of;
using test_support::TempDir;
using test_support::write_text;

const char* const kDrop = R"({"particles": {"list": [{"position": [0, 0.5], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-3, 0], [3, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 0.05, "output_interval": 0.01}})";

SweepOptions options(const TempDir& dir, std::vector<std::string> sets) {
  write_text(dir / "drop.json", kDrop);
  SweepOptions o;
  o.scene_file = (dir / "drop.json").string();
  o.sets = std::move(sets);
  o.output_dir = (dir / "sweep").string();
  o.cache_dir = (dir / "cache").string();
  o.quiet = true;
  o.no_plots = true;
  return o;
}

// The sweep's exit status and what it said on stderr.
std::string refusal(const SweepOptions& o, int& status) {
  return stderr_of(status, [&] { return sweep_command(o); });
}

TEST(SweepCommand, ABadSceneOrSetIsRefusedBeforeAnyRun) {
  TempDir dir("sweep_command");
  int status = -1;
  SweepOptions missing = options(dir, {"/time/dt=1e-4,2e-4"});
  missing.scene_file = (dir / "none.json").string();
  EXPECT_CONTAINS(refusal(missing, status), "error: " + missing.scene_file + ": /: expected a readable JSON scene file");
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(refusal(options(dir, {"time/dt=1e-4"}), status), "error: <scene>: --set: expected ");
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(refusal(options(dir, {"/time/dt="}), status), "--set");
  EXPECT_EQ(status, kExitBadInput);
  const std::string err = refusal(options(dir, {"compaction:/time/dt=1e-4"}), status);
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, (dir / "drop.json").string() + ": --set: expected the name of a scene of the chain (drop) before ':', found \"compaction\" in "
                       "\"compaction:/time/dt=1e-4\"");
  EXPECT_FALSE(fs::exists(dir / "sweep")) << "no folder for a refused sweep";
}

TEST(SweepCommand, RunCountsBelowOneAndSeedsWithoutAGeneratorAreRefused) {
  TempDir dir("sweep_command");
  int status = -1;
  SweepOptions o = options(dir, {"/time/dt=1e-4,2e-4"});
  o.jobs = 0;
  EXPECT_CONTAINS(refusal(o, status), "--jobs: expected a number of runs at once >= 1, found 0");
  EXPECT_EQ(status, kExitBadInput);
  o.jobs = 1;
  o.seeds = 0;
  EXPECT_CONTAINS(refusal(o, status), "--seeds: expected a number of runs per grid point >= 1, found 0");
  EXPECT_EQ(status, kExitBadInput);
  o.seeds = 2;
  EXPECT_CONTAINS(refusal(o, status), o.scene_file + ": /particles/generator: expected a generator to seed (--seeds 2 "
                                      "varies the seed of the chain's root scene, drop), found none: the scene lists "
                                      "its particles");
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_FALSE(fs::exists(dir / "sweep"));
}

TEST(SweepCommand, AFolderInUseIsRefused) {
  TempDir dir("sweep_command");
  SweepOptions o = options(dir, {"/time/dt=1e-4,2e-4"});
  const OutputFolder held(o.output_dir, false, true);
  int status = -1;
  EXPECT_CONTAINS(refusal(o, status), "error: " + o.output_dir + ": -o: expected an output folder no other run is writing "
                                      "into, found one in use by debrisbox process " + std::to_string(::getpid()));
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_FALSE(fs::exists(fs::path(o.output_dir) / "sweep.csv"));
}

TEST(SweepCommand, FailedRunsAreRowsWithTheirStatusAndMessageAndTheSweepExitsOne) {
  ASSERT_TRUE(test_support::sweep_child_guard_installed());
  TempDir dir("sweep_command");
  SweepOptions o = options(dir, {"/time/dt=1e-4,2e-4", "/description=a,b"});
  o.jobs = 2;
  int status = -1;
  stderr_of(status, [&] { return sweep_command(o); });
  EXPECT_EQ(status, kExitFailure);
  const std::string text = read_text(fs::path(o.output_dir) / "sweep.csv");
  EXPECT_CONTAINS(text, "\nrun,/time/dt,/description,seed,exit_status,wall_time_s,particle_steps_per_s,message\n");
  EXPECT_CONTAINS(text.substr(0, text.find('\n')), "grid /time/dt (2) x /description (2), 1 seed per point, 4 runs");
  const std::string failed = std::to_string(test_support::kSweepChildGuardStatus) + ",";
  for (const std::string row : {"\nrun-000,1e-4,a,,", "\nrun-001,1e-4,b,,", "\nrun-002,2e-4,a,,", "\nrun-003,2e-4,b,,"}) {
    EXPECT_CONTAINS(text, row + failed);
  }
  EXPECT_CONTAINS(text, "," + std::string(test_support::kSweepChildGuardError) + "\n") << "each run's error line";
  EXPECT_EQ(read_text(fs::path(o.output_dir) / "run-002" / "log.txt"),
            "error: " + std::string(test_support::kSweepChildGuardError) + "\n");
}

}  // namespace
}  // namespace debrisbox
