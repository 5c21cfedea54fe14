// The background frame worker (render/frame_worker.h): frames and video written, an error rethrown from
// finish(), no video left when abandoned.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "render/frame_worker.h"
#include "render/png_writer.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

TEST_F(RenderFiles, FrameWorkerWritesFramesAndVideo) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH";
  RenderStyle style;
  style.velocity_vectors = true;
  FrameWorker worker(dir_, dir_ / "run.mp4", 10,
                     [](const FrameSnapshot& s) { return front_view(s, 1, 0, 32, 160, 120); }, style);
  for (int i = 0; i < 5; ++i) {
    FrameSnapshot s = known_snapshot();
    s.time = 0.1 * i;
    for (auto& d : s.disks) d.x += i, d.vx = 3;
    EXPECT_TRUE(worker.submit(std::move(s)));
  }
  worker.finish();
  for (int i = 0; i < 5; ++i) {
    const RgbImage frame = read_png(worker.frame_path(i));
    EXPECT_EQ(frame.width, 160);
    EXPECT_EQ(frame.height, 120);
  }
  EXPECT_EQ(worker.frame_path(3), dir_ / "frames" / "frame_00003.png");
  EXPECT_FALSE(fs::exists(worker.frame_path(5)));
  const auto info = probe(dir_ / "run.mp4");
  EXPECT_EQ(info.at("nb_read_frames"), "5");
  EXPECT_EQ(info.at("width"), 160);
  const auto st = worker.stats();
  EXPECT_EQ(st.frames, 5);
  EXPECT_GT(st.render_seconds, 0);
  EXPECT_NO_THROW(worker.finish());  // idempotent
  EXPECT_FALSE(worker.submit(known_snapshot()));
}

TEST_F(RenderFiles, FrameWorkerRethrowsItsErrorFromFinish) {
  int calls = 0;
  FrameWorker worker(dir_, {}, 10,
                     [&calls](const FrameSnapshot&) {
                       if (++calls == 3) throw std::runtime_error("chooser broke");
                       return View{0, 0, 32, 160, 120};
                     },
                     RenderStyle{});
  for (int i = 0; i < 6; ++i) worker.submit(known_snapshot());  // may be dropped after the failure
  try {
    worker.finish();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "chooser broke");
  }
  EXPECT_TRUE(worker.failed());
  EXPECT_TRUE(fs::exists(worker.frame_path(1)));
  EXPECT_FALSE(fs::exists(worker.frame_path(2)));
}

TEST_F(RenderFiles, FrameWorkerAbandonedLeavesNoVideo) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg not on PATH";
  {
    FrameWorker worker(dir_, dir_ / "run.mp4", 10, [](const FrameSnapshot&) { return View{0, 0, 32, 160, 120}; },
                       RenderStyle{});
    for (int i = 0; i < 3; ++i) worker.submit(known_snapshot());
  }  // destroyed without finish(), e.g. the simulation threw
  EXPECT_FALSE(fs::exists(dir_ / "run.mp4"));
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find("run.mp4"), std::string::npos) << "left " << e.path();
  }
}

}  // namespace
}  // namespace debrisbox::render_test
