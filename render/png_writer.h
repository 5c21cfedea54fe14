// 8-bit RGB PNG files for the frames. Writes are atomic (temporary file in the same directory, fsync,
// rename), like every other output of debrisbox: a killed run never leaves half a frame.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace debrisbox {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // rows top to bottom, 3 bytes a pixel
};

// Writes `rgb` (width*height*3 bytes, rows top to bottom) as an 8-bit RGB PNG at `path`, replacing any file
// there; missing parent directories are created. `fast`: quicker, larger files (no filter search, fast
// zlib level) for frames written while a simulation runs. Throws std::runtime_error naming the path.
void write_png(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgb,
               bool fast = false);
void write_png(const std::filesystem::path& path, const RgbImage& image, bool fast = false);

// Reads any PNG as 8-bit RGB (alpha dropped, over black). Throws std::runtime_error naming the path.
RgbImage read_png(const std::filesystem::path& path);

}  // namespace debrisbox
