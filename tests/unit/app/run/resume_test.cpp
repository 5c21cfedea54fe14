// Which checkpoint a run continues from (src/app/run/resume.h): the one of this scene with the most steps, not
// after the end, never last_good.ckpt; the others passed over saying why; a named FILE refused with a
// SceneError saying why.
#include "app/run/resume.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/scene_error.h"
#include "io/atomic_file.h"
#include "io/states/checkpoint.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace fs = std::filesystem;
namespace {
using test_support::TempDir;

const std::string kHash = "00000000000000aa";

Checkpoint checkpoint(const std::string& hash, std::int64_t steps, const std::string& name = "box") {
  Checkpoint c;
  c.program_version = "test";
  c.scene_name = name;
  c.scene_hash = hash;
  c.dt = 1e-3;
  c.steps = steps;
  return c;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ResumeChoice, NewestCheckpointHasTheMostStepsAndSkipsTheUnfit) {
  const TempDir run("debrisbox_resume");
  const fs::path c = run / "checkpoints";
  write_checkpoint(c / "t0.1.ckpt", checkpoint(kHash, 100));
  write_checkpoint(c / "t0.3.ckpt", checkpoint(kHash, 300));
  write_checkpoint(c / "auto.ckpt", checkpoint(kHash, 250));
  write_checkpoint(c / "last_good.ckpt", checkpoint(kHash, 900));          // the watchdog's: never
  write_checkpoint(c / "other.ckpt", checkpoint("00000000000000bb", 800, "other"));  // another scene
  write_checkpoint(c / "late.ckpt", checkpoint(kHash, 2000));              // t = 2 s, after the end 1 s
  write_file_atomically(c / "junk.ckpt", "not a checkpoint at all, just text");
  write_file_atomically(c / "t0.9.ckpt.tmp", "a leftover temporary");      // not a .ckpt
  std::string skipped;
  const auto best = newest_checkpoint(run.path(), kHash, 1.0, &skipped);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->file, c / "t0.3.ckpt");
  EXPECT_EQ(best->checkpoint.steps, 300);
  EXPECT_EQ(best->run_dir, run.path());
  // Each file passed over is named with the reason; last_good.ckpt and non-checkpoints are not even read.
  EXPECT_TRUE(has(skipped, "skipped " + (c / "other.ckpt").string() + ": a checkpoint of scene other (hash 00000000000000bb"))
      << skipped;
  EXPECT_TRUE(has(skipped, "skipped " + (c / "late.ckpt").string() + ": a checkpoint at t = 2 s, after the end 1 s"))
      << skipped;
  EXPECT_TRUE(has(skipped, "skipped " + (c / "junk.ckpt").string() + ": " + (c / "junk.ckpt").string() +
                               ": not a debrisbox checkpoint"))
      << skipped;
  EXPECT_FALSE(has(skipped, "last_good")) << skipped;
  EXPECT_FALSE(has(skipped, ".tmp")) << skipped;
  EXPECT_FALSE(has(skipped, "t0.1.ckpt")) << skipped;  // fit, just older: not "skipped"
}

TEST(ResumeChoice, TheMostStepsWinWhereverTheFileIsListed) {
  // Twenty checkpoints with their steps shuffled against their names: whichever order the folder lists
  // them in, only one of them has the most steps.
  const TempDir run("debrisbox_resume");
  const int steps[20] = {130, 70, 190, 10, 150, 30, 110, 170, 50, 90, 200, 20, 140, 60, 180, 40, 120, 80, 160, 100};
  for (int k = 0; k < 20; ++k) {
    write_checkpoint(run / "checkpoints" / ("c" + std::to_string(k) + ".ckpt"), checkpoint(kHash, steps[k]));
  }
  const auto best = newest_checkpoint(run.path(), kHash, 1.0);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->checkpoint.steps, 200);
  EXPECT_EQ(best->file.filename(), "c10.ckpt");
}

TEST(ResumeChoice, AtTheEndIsStillFitHalfAStepLaterIsNot) {
  const TempDir run("debrisbox_resume");
  write_checkpoint(run / "checkpoints" / "final.ckpt", checkpoint(kHash, 1000));  // exactly t = 1
  const auto best = newest_checkpoint(run.path(), kHash, 1.0);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->checkpoint.steps, 1000);
  write_checkpoint(run / "checkpoints" / "final.ckpt", checkpoint(kHash, 1001));
  EXPECT_FALSE(newest_checkpoint(run.path(), kHash, 1.0).has_value());
}

TEST(ResumeChoice, EqualStepsAreDecidedByTheFileName) {
  const TempDir run("debrisbox_resume");
  // Whatever order the folder lists them in, the smaller name wins.
  write_checkpoint(run / "checkpoints" / "t0.5.ckpt", checkpoint(kHash, 500));
  write_checkpoint(run / "checkpoints" / "auto.ckpt", checkpoint(kHash, 500));
  const auto best = newest_checkpoint(run.path(), kHash, 1.0);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->file.filename(), "auto.ckpt");
}

TEST(ResumeChoice, NothingToResumeFrom) {
  const TempDir run("debrisbox_resume");
  EXPECT_FALSE(newest_checkpoint(run.path(), kHash, 1.0).has_value());  // no checkpoints folder
  fs::create_directories(run / "checkpoints");
  EXPECT_FALSE(newest_checkpoint(run.path(), kHash, 1.0).has_value());  // an empty one
  write_checkpoint(run / "checkpoints" / "last_good.ckpt", checkpoint(kHash, 10));
  EXPECT_FALSE(newest_checkpoint(run.path(), kHash, 1.0).has_value());  // only the watchdog's
  // --resume auto into a folder that does not exist yet starts from the beginning.
  EXPECT_FALSE(choose_resume("auto", run / "not-yet", kHash, 1.0, true).has_value());
}

TEST(ResumeChoice, ChooseResumeTakesAFolderOrAFile) {
  const TempDir run("debrisbox_resume");
  write_checkpoint(run / "checkpoints" / "t0.2.ckpt", checkpoint(kHash, 200));
  write_checkpoint(run / "checkpoints" / "t0.4.ckpt", checkpoint(kHash, 400));
  const auto from_auto = choose_resume("auto", run.path(), kHash, 1.0, true);
  ASSERT_TRUE(from_auto.has_value());
  EXPECT_EQ(from_auto->file, run / "checkpoints" / "t0.4.ckpt");
  const auto from_dir = choose_resume(run.path().string(), "elsewhere", kHash, 1.0, true);
  ASSERT_TRUE(from_dir.has_value());
  EXPECT_EQ(from_dir->checkpoint.steps, 400);
  // A file: its run folder is the one above checkpoints/, or its own folder otherwise.
  const auto file = choose_resume((run / "checkpoints" / "t0.2.ckpt").string(), "elsewhere", kHash, 1.0, true);
  ASSERT_TRUE(file.has_value());
  EXPECT_EQ(file->checkpoint.steps, 200);
  EXPECT_EQ(file->run_dir, run.path());
  write_checkpoint(run / "loose" / "x.ckpt", checkpoint(kHash, 100));
  EXPECT_EQ(choose_resume((run / "loose" / "x.ckpt").string(), "elsewhere", kHash, 1.0, true)->run_dir,
            run / "loose");
}

TEST(ResumeChoice, ANamedFileThatCannotContinueIsASceneErrorSayingWhy) {
  const TempDir run("debrisbox_resume");
  const auto error = [&](const fs::path& what) -> SceneError {
    try {
      choose_resume(what.string(), run.path(), kHash, 1.0, true);
    } catch (const SceneError& e) {
      return e;
    }
    ADD_FAILURE() << "accepted " << what;
    return SceneError("", "", "", "");
  };
  const SceneError missing = error(run / "missing.ckpt");
  EXPECT_EQ(missing.json_path(), "--resume");
  EXPECT_EQ(missing.found(), "no such file or folder");
  write_checkpoint(run / "other.ckpt", checkpoint("00000000000000bb", 10, "other"));
  const SceneError other = error(run / "other.ckpt");
  EXPECT_EQ(other.file(), (run / "other.ckpt").string());
  EXPECT_TRUE(has(other.found(), "a checkpoint of scene other")) << other.found();
  write_checkpoint(run / "late.ckpt", checkpoint(kHash, 5000));
  EXPECT_TRUE(has(error(run / "late.ckpt").found(), "after the end 1 s"));
  write_file_atomically(run / "junk.ckpt", "junk");
  const SceneError junk = error(run / "junk.ckpt");
  EXPECT_EQ(junk.expected(), "a readable debrisbox checkpoint");
  EXPECT_TRUE(has(junk.found(), "not a debrisbox checkpoint")) << junk.found();
}

}  // namespace
}  // namespace debrisbox
