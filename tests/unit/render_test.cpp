// The off-screen renderer (render/): views, colours, text, PNG, video and the background frame worker.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "frame_renderer.h"
#include "frame_worker.h"
#include "palette.h"
#include "png_writer.h"
#include "radius_classes.h"
#include "snapshot.h"
#include "text.h"
#include "video_encoder.h"
#include "yuv420.h"
#include "view.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

Rgb pixel(const std::vector<std::uint8_t>& rgb, int width, int col, int row) {
  const std::size_t i = (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(col)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

// Largest channel difference.
int distance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

bool dark(Rgb c) { return c.r < 128 && c.g < 128 && c.b < 128; }

int count_dark(const std::vector<std::uint8_t>& rgb, int width, int c0, int r0, int c1, int r1) {
  int n = 0;
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) n += dark(pixel(rgb, width, c, r)) ? 1 : 0;
  }
  return n;
}

int count_non_white(const std::vector<std::uint8_t>& rgb, int width, int c0, int r0, int c1, int r1) {
  int n = 0;
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) n += distance(pixel(rgb, width, c, r), kBackground) > 40 ? 1 : 0;
  }
  return n;
}

// A fresh directory per test, removed afterwards.
class RenderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("debrisbox_render_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

bool have_ffmpeg() { return VideoEncoder::on_path("ffmpeg") && VideoEncoder::on_path("ffprobe"); }

// ffprobe's view of the first video stream (codec_name, width, height, nb_read_frames, pix_fmt).
nlohmann::json probe(const fs::path& video) {
  const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                          "stream=codec_name,width,height,nb_read_frames,pix_fmt -of json '" +
                          video.string() + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run ffprobe");
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  if (::pclose(p) != 0) throw std::runtime_error("ffprobe failed on " + video.string() + ": " + out);
  return nlohmann::json::parse(out).at("streams").at(0);
}

// A 320x240 view of 32 m x 24 m centred on the origin: 10 px/m, world (x, y) at column 160 + 10 x,
// row 120 - 10 y.
View test_view() { return View{0, 0, 32.0, 320, 240}; }

// Three disks of different classes, one at the top of the view, and a wall element along the bottom.
FrameSnapshot known_snapshot() {
  FrameSnapshot s;
  s.time = 7.0;
  s.disks.push_back({-8, 0, 1.0, 0, 0, 0});  // small, at (80, 120)
  s.disks.push_back({0, 7, 1.5, 0, 0, 2});   // large, at (160, 50): upper part of the image
  s.disks.push_back({6, -3, 2.0, 0, 0, 3});  // boulder, at (220, 150)
  s.segments.push_back({-14, -8, 14, -8});   // wall along row 200
  return s;
}

// --- views ---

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

// --- classes, colours, numbers ---

TEST(RenderPalette, RadiusClassesFollowThePaper) {
  RadiusClasses c;
  c.boulder_radius = 1.5;
  EXPECT_EQ(c.classify(0.3), 0);
  EXPECT_EQ(c.classify(0.5), 1);
  EXPECT_EQ(c.classify(0.74), 1);
  EXPECT_EQ(c.classify(0.75), 2);
  EXPECT_EQ(c.classify(1.2), 2);
  EXPECT_EQ(c.classify(1.5), 3);
  const auto labels = c.labels();
  ASSERT_EQ(labels.size(), 4u);
  EXPECT_EQ(labels[0], "r < 0.5 m");
  EXPECT_EQ(labels[1], "0.5 m \u2264 r < 0.75 m");
  EXPECT_EQ(labels[2], "r \u2265 0.75 m");
  EXPECT_EQ(labels[3], "boulder (r = 1.5 m)");
}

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

TEST(RenderPalette, RoundScaleValues) {
  EXPECT_DOUBLE_EQ(round_down_nice(7.3), 5);
  EXPECT_DOUBLE_EQ(round_down_nice(19.9), 10);
  EXPECT_DOUBLE_EQ(round_down_nice(20), 20);
  EXPECT_DOUBLE_EQ(round_down_nice(1000), 1000);
  EXPECT_DOUBLE_EQ(round_down_nice(0.31), 0.2);
  EXPECT_DOUBLE_EQ(round_down_nice(3.2e6), 2e6);
}

// --- text ---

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

// --- frames ---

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

// --- files ---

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
}  // namespace debrisbox
