// Draws one FrameSnapshot into an RGB image off-screen: Mesa's OSMesa renders OpenGL 1.x into a buffer in
// memory, so frames need no display, no EGL and no GPU. Edges are anti-aliased analytically (disks are a
// textured quad with a soft edge, straight edges are feathered): OSMesa has no multisampling, and
// supersampling costs as many times the pixels. Optional supersampling (the scene drawn at `supersample`
// times the size and box-filtered down) smooths further. Text (time, legend, scale labels) is added
// afterwards on the CPU image through FreeType (text.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/states/frame_snapshot.h"
#include "render/radius_classes.h"
#include "render/view.h"

namespace debrisbox {

struct RenderStyle {
  enum class Colour { radius_class, speed } colour = Colour::radius_class;
  bool velocity_vectors = false;  // an arrow from each disk centre
  double vector_scale = 0;        // m of arrow per (m/s); 0: auto (the frame's top speed rounds to 6 % of the width)
  bool force_vectors = false;     // an arrow from each wall element's midpoint
  double force_scale = 0;         // m of arrow per (N/m); 0: auto, as for vector_scale
  std::string title;              // drawn top centre when not empty

  bool show_time = true;  // "TIME = 7.0 (s)" top left
  int time_decimals = 1;
  bool legend = true;     // top right: class swatches, or the speed colour bar
  bool scale_bar = true;  // bottom left: a round length in metres
  // Legend label of each radius class (index = FrameDisk::radius_class).
  std::vector<std::string> class_labels = RadiusClasses{}.labels();
  // Speed colouring range, m/s. speed_max <= speed_min: auto, 0 to the frame's top speed. A fixed range keeps
  // colours comparable between the frames of a video.
  double speed_min = 0, speed_max = 0;
};

class FrameRenderer {
 public:
  // An OSMesa context drawing width x height frames (supersampled internally when `supersample` > 1;
  // lowered if the size times `supersample` exceeds OSMesa's limit). Throws std::runtime_error if OSMesa or
  // the font is unavailable.
  FrameRenderer(int width, int height, int supersample = 1);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // The frame as width*height*3 bytes, RGB, rows top to bottom. The view's pixel size must be the
  // renderer's (std::invalid_argument otherwise). Call from one thread at a time.
  std::vector<std::uint8_t> render(const FrameSnapshot& snapshot, const View& view, const RenderStyle& style);
  // The same without a copy: the renderer's own image, valid until the next call.
  const std::vector<std::uint8_t>& draw(const FrameSnapshot& snapshot, const View& view, const RenderStyle& style);

  int width() const;
  int height() const;
  int supersample() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Makes llvmpipe rasterise on the thread that calls render() instead of handing each frame to helper
// threads (unless the user set LP_NUM_THREADS): on debris_flow.json's frames, 2.8 ms a frame against
// 4.0-4.5 ms with llvmpipe's default of one thread per core. llvmpipe reads it when the first context is
// made, and setenv is not safe beside other threads: call it first, before starting any thread.
void draw_on_calling_thread();

// The largest of 1, 2, 5 times a power of ten that is <= x (x > 0): the values of scale bars and arrows.
double round_down_nice(double x);

}  // namespace debrisbox
