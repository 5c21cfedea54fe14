#include "render/video_encoder.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/format.h"
#include "process/program_path.h"
#include "render/yuv420.h"

namespace debrisbox {
namespace {

// ffmpeg reading frames on stdin, its messages to `log`. It runs in a process group of its own, so that a Ctrl-C
// at the terminal reaches debrisbox alone (which writes a checkpoint, then stops ffmpeg itself), and it dies with
// the thread that started it: a debrisbox killed by SIGKILL must not leave an ffmpeg behind, still writing a video
// nobody will use into the folder that a resumed run is clearing.
SpawnOptions ffmpeg_streams(const std::filesystem::path& log) {
  SpawnOptions o;
  o.stdin_from = InputSource::pipe();
  o.stdout_to = OutputSink::null();
  o.stderr_to = OutputSink::to_file(log);
  o.own_process_group = true;
  o.parent_death_signal = SIGKILL;
  return o;
}

// ffmpeg's command line: I420 frames on stdin (yuv420.h), BT.709 at limited range, and the stream tagged so.
std::vector<std::string> ffmpeg_arguments(int width, int height, double fps, const std::string& preset, int threads,
                                          const std::string& output) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args = {"-y", "-loglevel", "error", "-f", "rawvideo", "-pixel_format",
                                   "yuv420p", "-video_size", size, "-framerate", format_double(fps, "%.6g"), "-i", "-",
                                   "-c:v", "libx264"};
  if (!preset.empty()) args.insert(args.end(), {"-preset", preset});
  if (threads > 0) args.insert(args.end(), {"-threads", std::to_string(threads)});
  // -f mp4: the format must not depend on the file name's extension.
  args.insert(args.end(), {"-pix_fmt", "yuv420p", "-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc",
                           "bt709", "-color_range", "tv", "-movflags", "+faststart", "-f", "mp4", output});
  return args;
}

}  // namespace

bool VideoEncoder::on_path(const std::string& name) { return find_on_path(name).has_value(); }

VideoEncoder::VideoEncoder(std::filesystem::path output, int width, int height, double fps, std::string preset,
                           int threads)
    : output_(std::move(output)), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("video " + output_.string() + ": size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive and even (yuv420p)");
  }
  if (!(fps > 0)) throw std::invalid_argument("video " + output_.string() + ": frame rate must be > 0");
  const std::optional<std::filesystem::path> ffmpeg = find_on_path("ffmpeg");
  if (!ffmpeg) {
    throw std::runtime_error("video " + output_.string() +
                             ": ffmpeg is not on PATH (Debian: apt-get install ffmpeg)");
  }
  const auto dir = output_.parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("video " + output_.string() + ": cannot create the directory: " + ec.message());
  // Hidden temporary names with this process's id, like every other temporary file of debrisbox, so that a
  // later run into the folder recognises what a killed one left (app/run/output_folder.h).
  const std::string pid = std::to_string(::getpid());
  temp_ = dir / ("." + output_.filename().string() + ".tmp." + pid);
  log_ = dir / ("." + output_.filename().string() + ".log.tmp." + pid);

  try {
    ffmpeg_.emplace(spawn(*ffmpeg, ffmpeg_arguments(width, height, fps, preset, threads, temp_.string()),
                          ffmpeg_streams(log_)));
  } catch (const SpawnError& e) {
    std::filesystem::remove(log_, ec);
    throw std::runtime_error("video " + output_.string() + ": cannot start ffmpeg (" + std::strerror(e.error()) +
                             (e.error() == ENOENT ? "; install it: apt-get install ffmpeg)" : ")"));
  }
  // A pipe of a whole frame (up to the system's limit, 1 MiB by default) instead of Linux's 64 KiB: ffmpeg
  // wakes once a frame instead of a dozen times. Best effort.
  ::fcntl(ffmpeg_->stdin_fd(), F_SETPIPE_SZ, static_cast<int>(std::min<std::size_t>(
                                      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3 / 2,
                                      std::size_t{1} << 20)));
}

VideoEncoder::~VideoEncoder() { abandon(); }

void VideoEncoder::abandon() noexcept {
  if (ffmpeg_) {
    ffmpeg_->close_stdin();
    ffmpeg_->kill_and_wait();  // our own child: the partial video is discarded anyway
    ffmpeg_.reset();
  }
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  std::filesystem::remove(log_, ec);
}

std::string VideoEncoder::log_tail() const {
  std::ifstream in(log_);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  if (s.size() > 2000) s = "..." + s.substr(s.size() - 2000);
  return s.empty() ? "no message" : s;
}

void VideoEncoder::add_frame(const std::vector<std::uint8_t>& rgb) { add_frame(rgb.data(), rgb.size()); }

void VideoEncoder::add_frame(const std::uint8_t* rgb, std::size_t size) {
  const std::size_t expected = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3;
  if (size != expected) {
    throw std::invalid_argument("video " + output_.string() + ": frame of " + std::to_string(size) +
                                " bytes, expected " + std::to_string(expected));
  }
  if (!ffmpeg_ || ffmpeg_->stdin_fd() < 0) throw std::runtime_error("video " + output_.string() + ": already closed");
  rgb_to_i420(rgb, width_, height_, yuv_);
  if (const int err = ffmpeg_->write_stdin(yuv_.data(), yuv_.size())) {
    // ffmpeg has gone: wait for it so that its message is complete.
    ffmpeg_->close_stdin();
    ffmpeg_->wait();
    const std::string msg = log_tail();
    abandon();
    throw std::runtime_error("video " + output_.string() + ": ffmpeg stopped reading frames (" + std::strerror(err) +
                             "): " + msg);
  }
  ++frames_;
}

void VideoEncoder::close() {
  if (!ffmpeg_) throw std::runtime_error("video " + output_.string() + ": already closed");
  if (frames_ == 0) {
    abandon();
    throw std::runtime_error("video " + output_.string() + ": no frames were given");
  }
  ffmpeg_->close_stdin();  // end of input: ffmpeg flushes and writes the moov atom
  const ChildExit status = ffmpeg_->wait();
  ffmpeg_.reset();
  if (!status.success()) {
    const std::string msg = log_tail();
    abandon();
    throw std::runtime_error("video " + output_.string() + ": ffmpeg failed (" + status.describe() + "): " + msg);
  }
  std::error_code ec;
  std::filesystem::rename(temp_, output_, ec);
  if (ec) {
    abandon();
    throw std::runtime_error("video " + output_.string() + ": cannot move it into place: " + ec.message());
  }
  std::filesystem::remove(log_, ec);
}

}  // namespace debrisbox
