// An H.264 MP4 (yuv420p, +faststart: plays in browsers) made by piping frames into Debian's ffmpeg (converted
// from RGB to I420 here: yuv420.h).
// ffmpeg runs as a child process, so encoding also runs in parallel with whoever produces the frames.
// The video appears at its path only when close() succeeds (written as .NAME.tmp.PID beside it, then renamed).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "process/child_process.h"

namespace debrisbox {

class VideoEncoder {
 public:
  // Starts `ffmpeg` (found on PATH). width and height must be even (yuv420p halves the chroma) and fps > 0:
  // std::invalid_argument otherwise. `preset`: libx264's -preset (empty: ffmpeg's default, "medium").
  // `threads`: libx264's threads (0: its default, from the CPUs this process may use). x264 writes the number
  // into the stream, so two encodings of the same frames are byte-identical only with the same number.
  // Throws std::runtime_error when ffmpeg cannot be started (e.g. not installed).
  VideoEncoder(std::filesystem::path output, int width, int height, double fps, std::string preset = {},
               int threads = 0);
  // Without a successful close(): stops ffmpeg and removes the partial video.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame: width*height*3 bytes, rows top to bottom. Throws std::runtime_error if ffmpeg has failed.
  void add_frame(const std::vector<std::uint8_t>& rgb);
  void add_frame(const std::uint8_t* rgb, std::size_t size);

  // Ends the stream, waits for ffmpeg and moves the video into place. Throws std::runtime_error with
  // ffmpeg's own message when it failed (or when no frame was given); the partial file is removed.
  void close();

  int frames() const { return frames_; }
  const std::filesystem::path& output() const { return output_; }

  // Whether an executable `name` (e.g. "ffmpeg", "ffprobe") is on PATH.
  static bool on_path(const std::string& name);

 private:
  void abandon() noexcept;
  std::string log_tail() const;

  std::filesystem::path output_, temp_, log_;
  int width_, height_;
  int frames_ = 0;
  std::optional<ChildProcess> ffmpeg_;  // until close() or abandon() has reaped it
  std::vector<std::uint8_t> yuv_;  // the frame being piped, converted (reused)
};

}  // namespace debrisbox
