// `debrisbox report RUN_DIR` (src/app/report/run_report.h) on hand-made run folders: what the page gathers (the
// plots sorted, the video the summary names when it is there, about eight frames first to last, the commands that
// reproduce the run, --until when it ended early), report.html written, and exit 2 for a folder that is no run.
#include "app/report/run_report.h"

#include <gtest/gtest.h>

#include <cstdio>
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

const char* const kSummary = R"({"scene": {"name": "wall impact", "file": "scenes/wall impact.json",
    "overrides": ["/time/end=5", "root:/particles/generator/seed=3"]},
  "time": {"from": 0, "to": 2.5}, "stopped_by": "end time", "settings": {"time": {"end": 5}},
  "frames": {"frames": 20, "video": "/elsewhere/wall impact.mp4"}})";

fs::path write_run(const TempDir& dir) {
  const fs::path run = dir / "run";
  write_text(run / "summary.json", kSummary);
  for (const char* p : {"plots/b.png", "plots/a.png", "plots/notes.txt", "plots/.hidden.png", "wall impact.mp4"}) {
    write_text(run / p, "x");
  }
  for (int k = 0; k < 20; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%05d.png", k);
    write_text(run / name, "x");
  }
  return run;
}

TEST(RunReport, ThePageGathersThePlotsTheVideoAndAStripOfFrames) {
  TempDir dir("run_report");
  const RunReport r = gather_run_report(write_run(dir));
  EXPECT_EQ(r.plots, (std::vector<std::string>{"plots/a.png", "plots/b.png"}));
  EXPECT_EQ(r.video, "wall impact.mp4") << "the summary's video, found in the run folder";
  ASSERT_EQ(r.frames.size(), 8u);
  EXPECT_EQ(r.frames.front(), "frames/frame_00000.png");
  EXPECT_EQ(r.frames[1], "frames/frame_00002.png") << "k (20 - 1) / 7";
  EXPECT_EQ(r.frames.back(), "frames/frame_00019.png");
  EXPECT_EQ(r.summary["scene"]["name"], "wall impact");
}

TEST(RunReport, TheCommandsReproduceTheRunAsTheSummaryRecordsIt) {
  TempDir dir("run_report");
  const RunReport r = gather_run_report(write_run(dir));
  ASSERT_EQ(r.commands.size(), 2u);
  EXPECT_EQ(r.commands[0], "debrisbox 'scenes/wall impact.json' --set /time/end=5 --set "
                           "root:/particles/generator/seed=3 --until 2.5")
      << "ended before its /time/end";
  EXPECT_EQ(r.commands[1], "debrisbox report 'out/wall impact'");
}

TEST(RunReport, AVideoThatIsNotThereAndFewFramesAreTakenAsTheyAre) {
  TempDir dir("run_report");
  const fs::path run = write_run(dir);
  fs::remove(run / "wall impact.mp4");
  for (int k = 3; k < 20; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%05d.png", k);
    fs::remove(run / name);
  }
  const RunReport r = gather_run_report(run);
  EXPECT_EQ(r.video, "");
  EXPECT_EQ(r.frames.size(), 3u);
}

TEST(RunReport, TheCommandWritesReportHtmlAndRefusesAFolderThatIsNoRun) {
  TempDir dir("run_report");
  const fs::path run = write_run(dir);
  int status = -1;
  const std::string out = stdout_of(status, [&] { return report_command(run.string()); });
  EXPECT_EQ(status, kExitDone);
  EXPECT_EQ(out, "report: " + (run / "report.html").string() + "\n");
  EXPECT_CONTAINS(read_text(run / "report.html"), "<h1>wall impact</h1>");
  fs::create_directories(dir / "empty");
  const std::string err = stderr_of(status, [&] { return report_command((dir / "empty").string()); });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_EQ(err, "error: " + (dir / "empty").string() + " is not a finished run: it holds no summary.json\n");
  write_text(dir / "odd" / "summary.json", "[1, 2]");
  EXPECT_THROW(gather_run_report(dir / "odd"), std::runtime_error) << "a summary that is not a run's";
}

}  // namespace
}  // namespace debrisbox
