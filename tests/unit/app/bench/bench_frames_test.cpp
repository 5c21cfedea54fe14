// `debrisbox bench --case frames` (src/app/bench/bench_frames.h): the report of what a frame costs, a row per usual
// size with every stage measured. Without ffmpeg on PATH (hidden here, which also keeps the test short) the video
// stages read 0 and the other stages are still measured; the numbers themselves are never asserted.
#include "app/bench/bench_frames.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "unit/support/expect.h"
#include "unit/support/scoped_env.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

TEST(BenchFrames, EachUsualSizeIsARowOfItsStagesCosts) {
  test_support::TempDir dir("bench_frames");
  const test_support::ScopedEnv path("PATH", dir.path().string());
  int unused = 0;
  const std::string out = test_support::stdout_of(unused, [] {
    bench_frames(0.0);
    return 0;
  });
  EXPECT_EQ(out.rfind("frames: CPU ms per frame of each stage, 1005 disks in a 150 m front close-up\n", 0), 0u) << out;
  for (const char* size : {"\n 640x360  ", "\n 854x480  ", "\n 960x540  ", "\n1280x720  "}) {
    const std::size_t at = out.find(size);
    ASSERT_NE(at, std::string::npos) << size;
    std::istringstream row(out.substr(at + 1, out.find('\n', at + 1) - at - 1));
    std::vector<std::string> cells;
    for (std::string c; row >> c;) cells.push_back(c);
    ASSERT_EQ(cells.size(), 8u) << size;
    EXPECT_GT(std::stod(cells[1]), 0.0) << "drawing, " << size;
    EXPECT_GT(std::stod(cells[2]), 0.0) << "PNG, " << size;
    EXPECT_EQ(cells[4], "0.00") << "no video without ffmpeg";
    EXPECT_EQ(cells[5], "0.00");
  }
  EXPECT_CONTAINS(out, "(video: I420 and the pipe, this side; ffmpeg: its CPU time; all: their sum, the CPU a frame takes)\n");
}

}  // namespace
}  // namespace debrisbox
