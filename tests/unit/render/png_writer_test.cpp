// PNG files (render/png_writer.h): both compressions round-trip, atomically, and errors name the path.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/png_writer.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

TEST_F(RenderFiles, PngRoundTrip) {
  const int w = 37, h = 23;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w * h * 3));
  std::mt19937 rng(4);
  for (auto& b : rgb) b = static_cast<std::uint8_t>(rng());
  for (bool fast : {false, true}) {
    const fs::path p = dir_ / "sub" / (fast ? "fast.png" : "a.png");
    write_png(p, w, h, rgb, fast);
    const RgbImage back = read_png(p);
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.rgb, rgb);
  }
  // No temporary left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "sub")) {
    ++files;
    EXPECT_EQ(e.path().extension(), ".png");
  }
  EXPECT_EQ(files, 2);
}

TEST_F(RenderFiles, PngErrorsNameThePath) {
  const fs::path blocker = dir_ / "file";
  write_png(blocker, 2, 2, std::vector<std::uint8_t>(12, 0));
  const fs::path bad = blocker / "frame.png";  // a "directory" that is a file
  try {
    write_png(bad, 2, 2, std::vector<std::uint8_t>(12, 0));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_png(dir_ / "x.png", 2, 2, std::vector<std::uint8_t>(5, 0)), std::runtime_error);
  EXPECT_THROW(read_png(dir_ / "missing.png"), std::runtime_error);
}

}  // namespace
}  // namespace debrisbox::render_test
