// 8-bit RGB PNG files for the frames. Writes are atomic (io/atomic_file.h: temporary file in the same
// directory, rename), like every other output of debrisbox: a killed run never leaves half a frame. Each
// file is also fsynced before the rename unless the caller defers that (`sync` false) and flushes once at
// the end (flush_file_system): 401 fsyncs cost debris_flow.json a second of wall time.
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
               bool fast = false, bool sync = true);
void write_png(const std::filesystem::path& path, const RgbImage& image, bool fast = false);

// Reads any PNG as 8-bit RGB (alpha dropped, over black). Throws std::runtime_error naming the path.
RgbImage read_png(const std::filesystem::path& path);

}  // namespace debrisbox
