// The folder a run writes into (src/app/run/output_folder.h): its lock against a second run (refused, or waited
// for), and what a killed run left there, cleared: stale temporary files always, the partial snapshots, the
// rolling checkpoint and the old summary only for a fresh start.
#include "app/run/output_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <thread>

#include "common/scene_error.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::read_text;
using test_support::scene_error_of;
using test_support::TempDir;
using test_support::write_text;

TEST(OutputFolder, ItIsCreatedAndLockedAgainstASecondRun) {
  TempDir dir("output_folder");
  const fs::path run = dir / "out" / "run";
  {
    const OutputFolder folder(run, false, true);
    EXPECT_TRUE(fs::is_directory(run));
    EXPECT_EQ(read_text(run / ".debrisbox.lock"), std::to_string(::getpid()) + "\n");
    const SceneError e = scene_error_of([&] { OutputFolder second(run, false, true); });
    EXPECT_EQ(e.file(), run.string());
    EXPECT_EQ(e.json_path(), "-o");
    EXPECT_EQ(e.expected(), "an output folder no other run is writing into");
    EXPECT_CONTAINS(e.found(), "one in use by debrisbox process " + std::to_string(::getpid()) + " (wait for it");
  }
  EXPECT_NO_THROW(OutputFolder(run, false, true)) << "free again once the first is gone";
}

TEST(OutputFolder, AWaitingRunGoesOnOnceTheFolderIsFree) {
  TempDir dir("output_folder");
  auto first = std::make_unique<OutputFolder>(dir / "cache", false, true);
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    first.reset();
  });
  const auto start = std::chrono::steady_clock::now();
  const OutputFolder second(dir / "cache", true, true);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  release.join();
  EXPECT_GE(waited, 0.09) << "it waited for the first";
}

TEST(OutputFolder, StaleTemporaryFilesAreClearedAndAFreshStartClearsTheRest) {
  TempDir dir("output_folder");
  const fs::path run = dir / "run";
  const std::string gone = ".summary.json.tmp.999999999";  // above any pid_max: no such process
  const std::string mine = ".series.csv.tmp." + std::to_string(::getpid());
  for (const fs::path& f : {run / gone, run / "checkpoints" / (".final.ckpt.tmp.999999999"), run / mine,
                            run / "series.csv", run / ".snapshots.bin.partial", run / "checkpoints" / "auto.ckpt",
                            run / "summary.json"}) {
    write_text(f, "x");
  }
  OutputFolder folder(run, false, true);
  std::vector<std::string> removed = folder.clear_leftovers(false);
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, (std::vector<std::string>{".summary.json.tmp.999999999", "checkpoints/.final.ckpt.tmp.999999999"}));
  EXPECT_TRUE(fs::exists(run / mine)) << "this process's own";
  EXPECT_TRUE(fs::exists(run / "summary.json")) << "a resumed run continues from what is left";
  removed = folder.clear_leftovers(true);
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, (std::vector<std::string>{".snapshots.bin.partial", "checkpoints/auto.ckpt", "summary.json"}));
  EXPECT_TRUE(fs::exists(run / "series.csv"));
}

}  // namespace
}  // namespace debrisbox
