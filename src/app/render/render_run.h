// `debrisbox render RUN_DIR`: draws a finished run's saved frame snapshots again (other view, colours,
// vectors, size) into frames/*.png and a video, without simulating.
#pragma once

#include <optional>
#include <string>

namespace debrisbox {

struct RenderOptions {
  std::string run_dir;
  std::string output_dir;  // empty: RUN_DIR/render
  std::optional<std::string> colour, view;
  std::optional<double> fps, front_width, rotation;
  std::optional<int> width, height;
  bool velocity_vectors = false, force_vectors = false;
};

int render_command(const RenderOptions& options);

}  // namespace debrisbox
