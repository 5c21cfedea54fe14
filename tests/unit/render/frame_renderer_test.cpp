// Frames drawn from known snapshots (render/frame_renderer.h): colours in place, labels, legend, scale bar,
// speed colouring, arrows, and the anti-aliased rim against its analytic coverage.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "io/states/frame_snapshot.h"
#include "render/frame_renderer.h"
#include "render/palette.h"
#include "render/view.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

TEST(RenderFrame, RoundScaleValues) {
  EXPECT_DOUBLE_EQ(round_down_nice(7.3), 5);
  EXPECT_DOUBLE_EQ(round_down_nice(19.9), 10);
  EXPECT_DOUBLE_EQ(round_down_nice(20), 20);
  EXPECT_DOUBLE_EQ(round_down_nice(1000), 1000);
  EXPECT_DOUBLE_EQ(round_down_nice(0.31), 0.2);
  EXPECT_DOUBLE_EQ(round_down_nice(3.2e6), 2e6);
}

TEST(RenderFrame, KnownSnapshotHasItsColoursInPlace) {
  FrameRenderer r(320, 240);
  RenderStyle style;
  const auto img = r.render(known_snapshot(), test_view(), style);
  ASSERT_EQ(img.size(), 320u * 240u * 3u);
  const int tol = 12;
  // The class colour at each disk centre (interior: no anti-aliasing there).
  EXPECT_LE(distance(pixel(img, 320, 80, 120), class_colour(0)), tol);
  EXPECT_LE(distance(pixel(img, 320, 160, 50), class_colour(2)), tol);
  EXPECT_LE(distance(pixel(img, 320, 220, 150), class_colour(3)), tol);
  // Background where there is nothing.
  EXPECT_EQ(pixel(img, 320, 120, 120), kBackground);
  EXPECT_EQ(pixel(img, 320, 160, 100), kBackground);
  EXPECT_EQ(pixel(img, 320, 300, 120), kBackground);
  // The wall element, dark grey along row 200, white a few pixels off it.
  for (int col : {40, 160, 280}) EXPECT_LE(distance(pixel(img, 320, col, 200), kWallColour), tol) << col;
  EXPECT_EQ(pixel(img, 320, 160, 206), kBackground);
  // Not flipped: the disk at the top of the view is in the upper rows, its mirror image is empty.
  EXPECT_EQ(pixel(img, 320, 160, 240 - 50), kBackground);
  // The outline is darker than the fill: just inside the large disk's edge (r = 15 px).
  const Rgb edge = pixel(img, 320, 160 + 14, 50);
  EXPECT_LT(edge.r + edge.g + edge.b, class_colour(2).r + class_colour(2).g + class_colour(2).b - 60);
  // The legend's boulder swatch is somewhere in the top right corner.
  bool swatch = false;
  for (int row = 0; row < 80 && !swatch; ++row) {
    for (int col = 200; col < 320 && !swatch; ++col) {
      swatch = distance(pixel(img, 320, col, row), class_colour(3)) <= tol;
    }
  }
  EXPECT_TRUE(swatch);
}

TEST(RenderFrame, TimeLabelIsDrawnTopLeft) {
  FrameRenderer r(320, 240);
  RenderStyle with;
  RenderStyle without;
  without.show_time = false;
  const auto a = r.render(known_snapshot(), test_view(), with);
  const auto b = r.render(known_snapshot(), test_view(), without);
  const int box = count_dark(a, 320, 0, 0, 110, 25);
  EXPECT_GT(box, 30);
  EXPECT_EQ(count_dark(b, 320, 0, 0, 110, 25), 0);
  // The same frame otherwise (the disks are far from the label).
  EXPECT_EQ(pixel(a, 320, 80, 120), pixel(b, 320, 80, 120));
  // Another time gives another label.
  FrameSnapshot later = known_snapshot();
  later.time = 12.5;
  const auto c = r.render(later, test_view(), with);
  EXPECT_NE(std::vector<std::uint8_t>(a.begin(), a.begin() + 320 * 25 * 3),
            std::vector<std::uint8_t>(c.begin(), c.begin() + 320 * 25 * 3));
}

TEST(RenderFrame, ScaleBarBottomLeft) {
  FrameRenderer r(320, 240);
  RenderStyle style;
  const auto a = r.render(FrameSnapshot{}, test_view(), style);
  style.scale_bar = false;
  const auto b = r.render(FrameSnapshot{}, test_view(), style);
  // 32 m wide: a 5 m bar, 50 px long.
  EXPECT_GT(count_dark(a, 320, 0, 200, 80, 240), 50);
  EXPECT_EQ(count_dark(b, 320, 0, 200, 80, 240), 0);
}

TEST(RenderFrame, SpeedColouring) {
  FrameSnapshot s;
  s.disks.push_back({-8, 0, 1.5, 0, 0, 3});   // at rest
  s.disks.push_back({0, 0, 1.5, 6, 8, 0});    // 10 m/s
  s.disks.push_back({8, 0, 1.5, 5, 0, 1});    // 5 m/s
  FrameRenderer r(320, 240);
  RenderStyle style;
  style.colour = RenderStyle::Colour::speed;
  style.speed_min = 0;
  style.speed_max = 10;
  const auto img = r.render(s, test_view(), style);
  EXPECT_LE(distance(pixel(img, 320, 80, 120), viridis(0)), 12);
  EXPECT_LE(distance(pixel(img, 320, 160, 120), viridis(1)), 12);
  EXPECT_LE(distance(pixel(img, 320, 240, 120), viridis(0.5)), 12);
  // Auto range: 0 to the frame's top speed.
  style.speed_max = 0;
  const auto autorange = r.render(s, test_view(), style);
  EXPECT_LE(distance(pixel(autorange, 320, 160, 120), viridis(1)), 12);
}

TEST(RenderFrame, VelocityAndForceArrows) {
  FrameSnapshot s;
  s.disks.push_back({-8, 4, 0.5, 10, 0, 0});     // moving right
  s.segments.push_back({-5, -6, 5, -6, 0, -2e6});  // pushed down, 2 MN/m
  FrameRenderer r(320, 240);
  RenderStyle plain;
  RenderStyle arrows;
  arrows.velocity_vectors = true;
  arrows.vector_scale = 0.5;  // 10 m/s -> 5 m -> 50 px
  arrows.force_vectors = true;
  arrows.force_scale = 2e-6;  // 2 MN/m -> 4 m -> 40 px
  const auto a = r.render(s, test_view(), plain);
  const auto b = r.render(s, test_view(), arrows);
  // Along the velocity arrow, right of the disk (disk edge at column 85, tip at 130).
  EXPECT_EQ(count_non_white(a, 320, 90, 76, 125, 84), 0);
  EXPECT_GT(count_non_white(b, 320, 90, 76, 125, 84), 20);
  // Below the wall element's midpoint (row 180), down to row 220.
  EXPECT_EQ(count_non_white(a, 320, 155, 185, 165, 215), 0);
  EXPECT_GT(count_non_white(b, 320, 155, 185, 165, 215), 20);
  // Scale arrows with their labels in the bottom right corner.
  EXPECT_EQ(count_dark(a, 320, 160, 190, 320, 240), 0);
  EXPECT_GT(count_dark(b, 320, 200, 190, 320, 240), 40);
  // Auto scales draw too.
  arrows.vector_scale = arrows.force_scale = 0;
  const auto c = r.render(s, test_view(), arrows);
  EXPECT_GT(count_non_white(c, 320, 90, 76, 110, 84), 5);
}

TEST(RenderFrame, WrongViewSizeIsRefused) {
  FrameRenderer r(320, 240);
  View v = test_view();
  v.width_px = 640;
  EXPECT_THROW(r.render(known_snapshot(), v, RenderStyle{}), std::invalid_argument);
}

TEST(RenderFrame, AntiAliasedEdges) {
  // Without supersampling, a disk's rim is covered in proportion to how far each pixel's centre lies inside
  // it (a one-pixel ramp): white a little more than half a pixel outside, the disk's own colours half a
  // pixel inside, and a blend of the outline and white where the rim crosses the pixel centre.
  FrameSnapshot s;
  s.disks.push_back({0, 0, 5.3, 0, 0, 3});
  RenderStyle style;
  style.show_time = style.legend = style.scale_bar = false;
  const View v = test_view();
  FrameRenderer r(320, 240, 1);
  const auto img = r.render(s, v, style);
  const PixelPoint c = to_pixel(v, 0, 0);
  const double radius = 5.3 * pixels_per_metre(v);  // 53 px
  const Rgb edge = outline_of(class_colour(3));
  int outside = 0, inside = 0, on_rim = 0;
  std::vector<int> seen(256, 0);
  for (int row = 60; row < 180; ++row) {
    for (int col = 100; col < 220; ++col) {
      const double d = std::hypot(col + 0.5 - c.col, row + 0.5 - c.row);
      const Rgb p = pixel(img, 320, col, row);
      seen[p.g] = 1;
      if (d >= radius + 0.6) {
        EXPECT_EQ(p, kBackground) << col << "," << row;
        ++outside;
      } else if (d <= radius - 0.6) {
        EXPECT_GT(distance(p, kBackground), 100) << col << "," << row;
        ++inside;
      } else if (std::abs(d - radius) < 0.15) {
        // Half covered: about halfway between the outline and white, channel by channel (within 20 %).
        for (auto [got, a, b] : {std::tuple{p.r, edge.r, kBackground.r}, {p.g, edge.g, kBackground.g},
                                 {p.b, edge.b, kBackground.b}}) {
          EXPECT_NEAR(got, 0.5 * (a + b), 0.2 * (b - a) + 2) << col << "," << row;
        }
        ++on_rim;
      }
    }
  }
  EXPECT_GT(outside, 1000);
  EXPECT_GT(inside, 1000);
  EXPECT_GT(on_rim, 20);
  int shades = 0;
  for (int x : seen) shades += x;
  EXPECT_GT(shades, 6);
}

}  // namespace
}  // namespace debrisbox::render_test
