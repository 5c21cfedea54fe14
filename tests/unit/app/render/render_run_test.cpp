// `debrisbox render RUN_DIR` (src/app/render/render_run.h) on a hand-made run folder (summary.json with its frame
// settings, snapshots.bin of three frames): every frame drawn again at the size asked for, and the refusals (exit
// 2) of a folder without snapshots, a frames file without frames, and options out of range.
#include "app/render/render_run.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/exit_status.h"
#include "io/states/snapshot_archive.h"
#include "render/frame_worker.h"
#include "render/png_writer.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::stderr_of;
using test_support::stdout_of;
using test_support::TempDir;
using test_support::write_text;

bool have_ffmpeg() { return std::system("command -v ffmpeg > /dev/null 2>&1") == 0; }

// A run "slide" with frames of 64 x 48 pixels and `frames` saved snapshots of two disks over a floor.
fs::path write_run(const TempDir& dir, int frames) {
  const fs::path run = dir / "slide";
  write_text(run / "summary.json", R"({"scene": {"name": "slide"}, "settings": {
      "output": {"frames": {"fps": 10, "width": 64, "height": 48}, "front_direction": [1, 0]}}})");
  SnapshotArchiveWriter archive(run / "snapshots.bin", "test run");
  for (int k = 0; k < frames; ++k) {
    FrameSnapshot s;
    s.time = 0.1 * k;
    s.disks = {{0.1 * k, 0.2, 0.2, 1, 0, 0}, {1, 0.3, 0.3, 0, 0, 0}};
    s.segments = {{-2, 0, 2, 0, 0, 0}};
    archive.append(s);
  }
  archive.commit();
  return run;
}

TEST(RenderRun, EverySavedFrameIsDrawnAgainAtTheSizeAsked) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg not on PATH";
  TempDir dir("render_run");
  RenderOptions o;
  o.run_dir = write_run(dir, 3).string();
  o.width = 80;
  o.height = 60;
  o.colour = "speed";
  int status = -1;
  const std::string out = stdout_of(status, [&] { return render_command(o); });
  EXPECT_EQ(status, kExitDone);
  const fs::path render = fs::path(o.run_dir) / "render";
  for (int k = 0; k < 3; ++k) {
    const RgbImage png = read_png(FrameWorker::frame_file(render, k));
    EXPECT_EQ(png.width, 80);
    EXPECT_EQ(png.height, 60);
  }
  EXPECT_FALSE(fs::exists(FrameWorker::frame_file(render, 3)));
  EXPECT_TRUE(fs::exists(render / "slide.mp4"));
  EXPECT_EQ(out.rfind("3 frames and " + (render / "slide.mp4").string() + " (per frame: drawing ", 0), 0u) << out;
}

TEST(RenderRun, AFolderWithoutSavedFramesIsRefused) {
  TempDir dir("render_run");
  RenderOptions o;
  o.run_dir = (dir / "none").string();
  int status = -1;
  std::string err = stderr_of(status, [&] { return render_command(o); });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "error: " + o.run_dir + ": ");
  EXPECT_CONTAINS(err, " (render needs a finished run whose scene asked for frames)\n");
  o.run_dir = write_run(dir, 0).string();
  err = stderr_of(status, [&] { return render_command(o); });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "snapshots.bin holds no frames");
}

TEST(RenderRun, OptionsOutOfRangeAreRefusedBeforeAnythingIsDrawn) {
  TempDir dir("render_run");
  RenderOptions o;
  o.run_dir = write_run(dir, 2).string();
  int status = -1;
  o.colour = "blue";
  EXPECT_EQ(stderr_of(status, [&] { return render_command(o); }), "error: --colour: expected radius or speed, found blue\n");
  EXPECT_EQ(status, kExitBadInput);
  o.colour.reset();
  o.view = "side";
  EXPECT_EQ(stderr_of(status, [&] { return render_command(o); }), "error: --view: expected front or domain, found side\n");
  o.view.reset();
  o.width = 81;
  EXPECT_EQ(stderr_of(status, [&] { return render_command(o); }),
            "error: --width/--height: expected even sizes of at least 16 pixels, found 81x48\n");
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_FALSE(fs::exists(fs::path(o.run_dir) / "render"));
}

}  // namespace
}  // namespace debrisbox
