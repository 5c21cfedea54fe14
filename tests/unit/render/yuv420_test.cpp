// RGB to I420 (render/yuv420.h): the BT.709 limited-range formula, and the planes' layout.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <tuple>
#include <vector>

#include "render/yuv420.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

TEST(RenderYuv, Bt709LimitedRangeMatchesTheFormula) {
  // ITU-R BT.709: Y' = 16 + 219 (0.2126 R + 0.7152 G + 0.0722 B) / 255, Cb and Cr at 224 levels around 128.
  auto ideal = [](double r, double g, double b) {
    const double y = (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255;
    return std::tuple{16 + 219 * y, 128 + 224 * (b / 255 - y) / 1.8556, 128 + 224 * (r / 255 - y) / 1.5748};
  };
  EXPECT_EQ(bt709_limited(255, 255, 255).y, 235);
  EXPECT_EQ(bt709_limited(0, 0, 0).y, 16);
  for (int grey : {0, 77, 128, 255}) {  // no chroma in greys
    EXPECT_EQ(bt709_limited(grey, grey, grey).cb, 128);
    EXPECT_EQ(bt709_limited(grey, grey, grey).cr, 128);
  }
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const int r = static_cast<int>(rng() % 256), g = static_cast<int>(rng() % 256), b = static_cast<int>(rng() % 256);
    const auto [y, cb, cr] = ideal(r, g, b);
    const Yuv got = bt709_limited(r, g, b);
    EXPECT_NEAR(got.y, y, 0.6) << r << " " << g << " " << b;  // rounding to the nearest code, plus slack
    EXPECT_NEAR(got.cb, cb, 0.6) << r << " " << g << " " << b;
    EXPECT_NEAR(got.cr, cr, 0.6) << r << " " << g << " " << b;
  }
}

TEST(RenderYuv, I420PlanesHoldLumaPerPixelAndChromaPerBlock) {
  // 4x2 pixels: two 2x2 blocks, one uniform red, one of four different colours.
  const std::vector<std::uint8_t> rgb = {255, 0, 0, 255, 0, 0, 0, 0, 0,     255, 255, 255,
                                         255, 0, 0, 255, 0, 0, 0, 0, 255, 0,   255, 0};
  std::vector<std::uint8_t> yuv;
  rgb_to_i420(rgb.data(), 4, 2, yuv);
  ASSERT_EQ(yuv.size(), 12u);
  for (int p = 0; p < 8; ++p) {
    EXPECT_EQ(yuv[p], bt709_limited(rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]).y) << p;
  }
  EXPECT_EQ(yuv[8], bt709_limited(255, 0, 0).cb);  // Cb of the red block
  EXPECT_EQ(yuv[10], bt709_limited(255, 0, 0).cr);  // Cr of the red block
  // The mixed block's chroma is that of its mean colour (64, 127.5, 127.5), within rounding.
  EXPECT_NEAR(yuv[9], bt709_limited(64, 128, 128).cb, 1);
  EXPECT_NEAR(yuv[11], bt709_limited(64, 128, 128).cr, 1);
}

}  // namespace
}  // namespace debrisbox::render_test
