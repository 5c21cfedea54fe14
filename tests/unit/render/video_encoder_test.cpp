// MP4 through ffmpeg (render/video_encoder.h): codec, size and frame count, colours decoded back, refused
// sizes, abandoned and failed encodings leaving nothing behind.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/frame_renderer.h"
#include "render/video_encoder.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

TEST_F(RenderFiles, VideoHasTheFramesSizeAndCodec) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH";
  FrameRenderer r(160, 120);
  const fs::path out = dir_ / "clip.mp4";
  {
    VideoEncoder video(out, 160, 120, 6);
    FrameSnapshot s = known_snapshot();
    for (int i = 0; i < 12; ++i) {
      s.time = i / 6.0;
      s.disks[0].x = -12 + 2 * i;
      video.add_frame(r.render(s, View{0, 0, 32, 160, 120}, RenderStyle{}));
    }
    EXPECT_FALSE(fs::exists(out));  // only the temporary file until close()
    video.close();
    EXPECT_EQ(video.frames(), 12);
  }
  ASSERT_TRUE(fs::exists(out));
  const auto info = probe(out);
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("width"), 160);
  EXPECT_EQ(info.at("height"), 120);
  EXPECT_EQ(info.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(info.at("nb_read_frames"), "12");
  // Only the video is left.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1);
}

TEST_F(RenderFiles, VideoDecodesBackToTheFrameColours) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg not on PATH";
  FrameRenderer r(160, 120);
  const fs::path out = dir_ / "colours.mp4";
  const View v{0, 0, 32, 160, 120};
  RenderStyle style;
  style.show_time = style.legend = style.scale_bar = false;
  const auto frame = r.render(known_snapshot(), v, style);
  {
    VideoEncoder video(out, 160, 120, 6, "ultrafast");
    for (int i = 0; i < 3; ++i) video.add_frame(frame);
    video.close();
  }
  // ffmpeg decodes with the matrix the stream is tagged with (BT.709).
  const std::string cmd = "ffmpeg -v error -i '" + out.string() + "' -frames:v 1 -f rawvideo -pix_fmt rgb24 -";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_TRUE(p);
  std::vector<std::uint8_t> back(160 * 120 * 3);
  const std::size_t got = std::fread(back.data(), 1, back.size(), p);
  ASSERT_EQ(::pclose(p), 0);
  ASSERT_EQ(got, back.size());
  // Where the frame is flat (background, disk interiors), the decoded colour is the drawn one: H.264's
  // loss and the 8-bit conversions stay within 10 levels per channel there.
  int checked = 0;
  for (int row = 2; row < 118; row += 3) {
    for (int col = 2; col < 158; col += 3) {
      const Rgb want = pixel(frame, 160, col, row);
      bool flat = true;
      for (int dr = -2; dr <= 2; ++dr) {
        for (int dc = -2; dc <= 2; ++dc) flat = flat && pixel(frame, 160, col + dc, row + dr) == want;
      }
      if (!flat) continue;
      const Rgb have = pixel(back, 160, col, row);
      EXPECT_LE(std::abs(have.r - want.r), 10) << col << "," << row;
      EXPECT_LE(std::abs(have.g - want.g), 10) << col << "," << row;
      EXPECT_LE(std::abs(have.b - want.b), 10) << col << "," << row;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST_F(RenderFiles, VideoRefusesOddSizesAndLeavesNothingWhenAbandoned) {
  EXPECT_THROW(VideoEncoder(dir_ / "odd.mp4", 161, 120, 6), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(dir_ / "odd.mp4", 160, 0, 6), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(dir_ / "odd.mp4", 160, 120, 0), std::invalid_argument);
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg not on PATH";
  {
    VideoEncoder video(dir_ / "gone.mp4", 160, 120, 6);
    video.add_frame(std::vector<std::uint8_t>(160 * 120 * 3, 128));
    EXPECT_THROW(video.add_frame(std::vector<std::uint8_t>(10, 0)), std::invalid_argument);
  }  // no close()
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(RenderFiles, VideoReportsFfmpegsOwnError) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg not on PATH";
  // libx264 refuses an unknown preset: ffmpeg exits, and its message reaches the exception whether the
  // failure shows on a write (broken pipe, which must not kill the process) or at close().
  std::string message;
  try {
    VideoEncoder video(dir_ / "bad.mp4", 160, 120, 6, "no-such-preset");
    const std::vector<std::uint8_t> frame(160 * 120 * 3, 200);
    for (int i = 0; i < 200; ++i) video.add_frame(frame);
    video.close();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("ffmpeg"), std::string::npos) << message;
  EXPECT_NE(message.find("bad.mp4"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace debrisbox::render_test
