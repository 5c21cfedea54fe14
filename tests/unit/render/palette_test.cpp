// The renderer's colours (render/palette.h): boulders stand out, viridis runs dark to light.
#include <gtest/gtest.h>

#include "render/palette.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

TEST(RenderPalette, BouldersStandOutAndViridisRunsPurpleToYellow) {
  for (int c = 0; c < 3; ++c) EXPECT_GT(distance(class_colour(c), class_colour(3)), 60) << c;
  EXPECT_GT(distance(class_colour(3), kWallColour), 60);
  EXPECT_EQ(viridis(0), (Rgb{68, 1, 84}));
  EXPECT_EQ(viridis(1), (Rgb{253, 231, 37}));
  EXPECT_EQ(viridis(-3), viridis(0));
  EXPECT_EQ(viridis(7), viridis(1));
  EXPECT_EQ(viridis(0.5), (Rgb{33, 145, 140}));
  // Lightness grows along the map.
  auto luma = [](Rgb c) { return 0.3 * c.r + 0.59 * c.g + 0.11 * c.b; };
  for (int i = 0; i < 10; ++i) EXPECT_LT(luma(viridis(i / 10.0)), luma(viridis((i + 1) / 10.0)));
}

}  // namespace
}  // namespace debrisbox::render_test
