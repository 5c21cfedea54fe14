// Views (render/view.h): the world-to-pixel mapping, its rotation, and the views fitted to a box, the
// whole domain or the front.
#include <gtest/gtest.h>

#include <cmath>

#include "io/states/frame_snapshot.h"
#include "render/view.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RenderView, PixelMappingHasYUpAndRowZeroAtTheTop) {
  const View v = test_view();
  EXPECT_DOUBLE_EQ(pixels_per_metre(v), 10.0);
  EXPECT_DOUBLE_EQ(view_height_m(v), 24.0);
  const PixelPoint c = to_pixel(v, 0, 0);
  EXPECT_DOUBLE_EQ(c.col, 160);
  EXPECT_DOUBLE_EQ(c.row, 120);
  const PixelPoint top = to_pixel(v, 0, 12);  // top edge of the shown world
  EXPECT_NEAR(top.row, 0, 1e-12);
  const PixelPoint right = to_pixel(v, 16, 0);
  EXPECT_NEAR(right.col, 320, 1e-12);
  double x = 0, y = 0;
  to_world(v, {37.5, 201.25}, x, y);
  const PixelPoint back = to_pixel(v, x, y);
  EXPECT_NEAR(back.col, 37.5, 1e-9);
  EXPECT_NEAR(back.row, 201.25, 1e-9);
}

TEST(RenderView, RotationTurnsTheWorldBeforeDrawing) {
  // Rotating by +90°: the world's +x direction points up in the image.
  View v = test_view();
  v.rotation = kPi / 2;
  const PixelPoint p = to_pixel(v, 5, 0);
  EXPECT_NEAR(p.col, 160, 1e-9);
  EXPECT_NEAR(p.row, 70, 1e-9);
  // A slope-frame scene (x along a 30° slope) drawn with world vertical up: the slope direction
  // (cos 30°, 0) in slope coordinates is drawn going down to the right at 30°.
  v.rotation = -kPi / 6;
  const PixelPoint q = to_pixel(v, 10, 0);
  EXPECT_NEAR(q.col - 160, 100 * std::cos(kPi / 6), 1e-9);
  EXPECT_NEAR(q.row - 120, 100 * std::sin(kPi / 6), 1e-9);
  double x = 0, y = 0;
  to_world(v, q, x, y);
  EXPECT_NEAR(x, 10, 1e-9);
  EXPECT_NEAR(y, 0, 1e-9);
}

TEST(RenderView, FitViewShowsTheWholeBoxWithItsMargin) {
  for (double rot : {0.0, 0.3, -kPi / 6}) {
    const View v = fit_view(-3, 10, 97, 40, 640, 360, 0.05, rot);
    for (double x : {-3.0, 97.0}) {
      for (double y : {10.0, 40.0}) {
        const PixelPoint p = to_pixel(v, x, y);
        EXPECT_GE(p.col, 0.05 * 640 - 1e-6) << rot;
        EXPECT_LE(p.col, 0.95 * 640 + 1e-6) << rot;
        EXPECT_GE(p.row, -1e-6) << rot;
        EXPECT_LE(p.row, 360 + 1e-6) << rot;
      }
    }
  }
  // Unrotated and wide: the box spans exactly 90 % of the width, centred.
  const View v = fit_view(-3, 10, 97, 40, 640, 360);
  EXPECT_NEAR(v.width_m, 100 / 0.9, 1e-9);
  EXPECT_NEAR(v.cx, 47, 1e-9);
  EXPECT_NEAR(v.cy, 25, 1e-9);
  // A degenerate box still gives a usable view.
  const View d = fit_view(1, 1, 1, 1, 100, 100);
  EXPECT_GT(d.width_m, 0);
}

TEST(RenderView, WholeDomainIncludesDisksAndWalls) {
  FrameSnapshot s = known_snapshot();
  const View v = whole_domain_view(s, 320, 240, 0.05);
  for (const auto& d : s.disks) {
    for (double dx : {-d.r, d.r}) {
      const PixelPoint p = to_pixel(v, d.x + dx, d.y);
      EXPECT_GT(p.col, 0);
      EXPECT_LT(p.col, 320);
    }
  }
  EXPECT_GT(to_pixel(v, -14, -8).col, 0);
  EXPECT_LT(to_pixel(v, 14, -8).col, 320);
  EXPECT_LT(to_pixel(v, 0, -8).row, 240);
  EXPECT_GT(to_pixel(v, 0, 8.5).row, 0);
  const View empty = whole_domain_view(FrameSnapshot{}, 320, 240);
  EXPECT_GT(empty.width_m, 0);
}

TEST(RenderView, FrontViewFollowsTheFront) {
  FrameSnapshot s;
  for (int i = 0; i <= 50; ++i) s.disks.push_back({static_cast<double>(i), 2.0, 0.5, 0, 0, 0});
  s.disks.push_back({10, 30, 0.5, 0, 0, 0});  // a disk far behind and high: outside the close-up's stretch
  const View v = front_view(s, 1, 0, 20, 640, 360);
  EXPECT_NEAR(v.cx, 50.5, 1e-9);  // front = largest x + r
  EXPECT_NEAR(v.cy, 2.0, 1e-9);   // across: the disks within 10 m behind the front
  EXPECT_DOUBLE_EQ(v.width_m, 20);
  // A quarter of the view ahead of the front.
  const View a = front_view(s, 1, 0, 20, 640, 360, 0, 0.25);
  EXPECT_NEAR(a.cx, 50.5 - 5, 1e-9);
  EXPECT_NEAR(to_pixel(a, 50.5, 2).col, 0.75 * 640, 1e-9);
  // Along another direction: the disk furthest along -x.
  const View b = front_view(s, -1, 0, 20, 640, 360);
  EXPECT_NEAR(b.cx, -0.5, 1e-9);
}

}  // namespace
}  // namespace debrisbox::render_test
