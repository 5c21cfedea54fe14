// What several of the renderer's tests share: reading pixels back, a known snapshot and its view, a scratch
// folder per test, and ffprobe's view of a video.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/states/frame_snapshot.h"
#include "render/palette.h"
#include "render/video_encoder.h"
#include "render/view.h"
#include "unit/support/temp_dir.h"

namespace debrisbox::render_test {

namespace fs = std::filesystem;

inline Rgb pixel(const std::vector<std::uint8_t>& rgb, int width, int col, int row) {
  const std::size_t i = (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(col)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

// Largest channel difference.
inline int distance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

inline bool dark(Rgb c) { return c.r < 128 && c.g < 128 && c.b < 128; }

inline int count_dark(const std::vector<std::uint8_t>& rgb, int width, int c0, int r0, int c1, int r1) {
  int n = 0;
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) n += dark(pixel(rgb, width, c, r)) ? 1 : 0;
  }
  return n;
}

inline int count_non_white(const std::vector<std::uint8_t>& rgb, int width, int c0, int r0, int c1, int r1) {
  int n = 0;
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) n += distance(pixel(rgb, width, c, r), kBackground) > 40 ? 1 : 0;
  }
  return n;
}

// A fresh directory per test, removed afterwards.
class RenderFiles : public ::testing::Test {
 protected:
  test_support::TempDir temp_{"debrisbox_render_test"};
  const fs::path dir_ = temp_.path();
};

inline bool have_ffmpeg() { return VideoEncoder::on_path("ffmpeg") && VideoEncoder::on_path("ffprobe"); }

// ffprobe's view of the first video stream (codec_name, width, height, nb_read_frames, pix_fmt).
inline nlohmann::json probe(const fs::path& video) {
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
inline View test_view() { return View{0, 0, 32.0, 320, 240}; }

// Three disks of different classes, one at the top of the view, and a wall element along the bottom.
inline FrameSnapshot known_snapshot() {
  FrameSnapshot s;
  s.time = 7.0;
  s.disks.push_back({-8, 0, 1.0, 0, 0, 0});  // small, at (80, 120)
  s.disks.push_back({0, 7, 1.5, 0, 0, 2});   // large, at (160, 50): upper part of the image
  s.disks.push_back({6, -3, 2.0, 0, 0, 3});  // boulder, at (220, 150)
  s.segments.push_back({-14, -8, 14, -8});   // wall along row 200
  return s;
}

}  // namespace debrisbox::render_test
