// Text through FreeType (render/text.h): measuring, drawing, clipping, and a missing font.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "render/palette.h"
#include "render/text.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

TEST(RenderText, DrawsAStringWithTheDejaVuFont) {
  TextRenderer text;
  const int w = 200, h = 40;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(w * h * 3), 255);
  const auto e = text.measure("TIME = 7.0 (s)", 16);
  EXPECT_GT(e.width, 60);
  EXPECT_LT(e.width, 200);
  EXPECT_GT(e.ascent, 10);
  EXPECT_GT(text.measure("TIME = 17.0 (s)", 16).width, e.width);
  const int advance = text.draw(img.data(), w, h, "TIME = 7.0 (s)", 5, 5, 16, kInkColour);
  EXPECT_EQ(advance, e.width);
  EXPECT_GT(count_dark(img, w, 0, 0, w, h), 40);
  EXPECT_EQ(count_dark(img, w, 5 + e.width + 2, 0, w, h), 0);  // nothing beyond the advance
  // Clipped, not crashing, off the image; non-ASCII characters are drawn.
  text.draw(img.data(), w, h, "\u2264 \u2265 clipped", -30, 30, 16, kInkColour);
  EXPECT_EQ(decode_utf8("a\u2264b").size(), 3u);
}

TEST(RenderText, MissingFontIsAClearError) {
  try {
    TextRenderer t("/nonexistent/Font.ttf");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/Font.ttf"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace debrisbox::render_test
