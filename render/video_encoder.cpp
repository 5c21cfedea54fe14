#include "render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

extern char** environ;

#include "common/format.h"
#include "render/yuv420.h"

namespace debrisbox {
namespace {

// Blocks SIGPIPE in this thread while writing to ffmpeg, so that an ffmpeg which died makes write() fail
// with EPIPE (reported as an error) instead of killing the whole simulation; a SIGPIPE raised meanwhile is
// consumed before the mask is restored.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlock() {
    if (!was_pending_) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t pipe_, old_;
  bool was_pending_ = false;
};

// The executable `name` on PATH, or empty.
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string_view rest(path);
  while (true) {
    const auto colon = rest.find(':');
    std::string dir(rest.substr(0, colon));
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) return {};
    rest.remove_prefix(colon + 1);
  }
}

// Starts ffmpeg (`exe`, found beforehand: only async-signal-safe calls run between fork and exec) reading
// `input`, its messages to `log`. It runs in a process group of its own, so that a Ctrl-C at the terminal
// reaches debrisbox alone (which writes a checkpoint, then stops ffmpeg itself), and it dies with the thread
// that started it (PR_SET_PDEATHSIG): a debrisbox killed by SIGKILL must not leave an ffmpeg behind, still
// writing a video nobody will use into the folder that a resumed run is clearing. Returns 0 or an errno.
int start_ffmpeg(const std::string& exe, char* const* argv, int input, const char* log, pid_t& child) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) return errno;
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    ::setpgid(0, 0);
    const int err = ::open(log, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int out = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (err < 0 || out < 0 || ::dup2(input, STDIN_FILENO) < 0 || ::dup2(out, STDOUT_FILENO) < 0 ||
        ::dup2(err, STDERR_FILENO) < 0) {
      ::_exit(127);
    }
    ::execve(exe.c_str(), argv, environ);
    ::_exit(127);
  }
  child = pid;
  return 0;
}

// ffmpeg's command line: I420 frames on stdin (yuv420.h), BT.709 at limited range, and the stream tagged so.
std::vector<std::string> ffmpeg_arguments(int width, int height, double fps, const std::string& preset, int threads,
                                          const std::string& output) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args = {"ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo", "-pixel_format",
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

bool VideoEncoder::on_path(const std::string& name) { return !find_on_path(name).empty(); }

VideoEncoder::VideoEncoder(std::filesystem::path output, int width, int height, double fps, std::string preset,
                           int threads)
    : output_(std::move(output)), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("video " + output_.string() + ": size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive and even (yuv420p)");
  }
  if (!(fps > 0)) throw std::invalid_argument("video " + output_.string() + ": frame rate must be > 0");
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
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

  std::vector<std::string> args = ffmpeg_arguments(width, height, fps, preset, threads, temp_.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // O_CLOEXEC: no other child (e.g. a second encoder) inherits the write end, which would keep ffmpeg
  // from ever seeing the end of its input.
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error("video " + output_.string() + ": pipe: " + std::strerror(errno));
  }
  const int rc = start_ffmpeg(ffmpeg, argv.data(), fds[0], log_.c_str(), pid_);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    std::filesystem::remove(log_, ec);
    throw std::runtime_error("video " + output_.string() + ": cannot start ffmpeg (" + std::strerror(rc) +
                             (rc == ENOENT ? "; install it: apt-get install ffmpeg)" : ")"));
  }
  pipe_fd_ = fds[1];
  // A pipe of a whole frame (up to the system's limit, 1 MiB by default) instead of Linux's 64 KiB: ffmpeg
  // wakes once a frame instead of a dozen times. Best effort.
  ::fcntl(pipe_fd_, F_SETPIPE_SZ, static_cast<int>(std::min<std::size_t>(
                                      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3 / 2,
                                      std::size_t{1} << 20)));
}

VideoEncoder::~VideoEncoder() { abandon(); }

void VideoEncoder::abandon() noexcept {
  if (pipe_fd_ >= 0) ::close(pipe_fd_), pipe_fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);  // our own child: the partial video is discarded anyway
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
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
  if (pipe_fd_ < 0) throw std::runtime_error("video " + output_.string() + ": already closed");
  rgb_to_i420(rgb, width_, height_, yuv_);
  SigpipeBlock block;
  const auto* p = yuv_.data();
  std::size_t left = yuv_.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      // ffmpeg has gone: wait for it so that its message is complete.
      ::close(pipe_fd_), pipe_fd_ = -1;
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
      const std::string msg = log_tail();
      abandon();
      throw std::runtime_error("video " + output_.string() + ": ffmpeg stopped reading frames (" +
                               std::strerror(err) + "): " + msg);
    }
    p += n, left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::close() {
  if (pid_ <= 0) throw std::runtime_error("video " + output_.string() + ": already closed");
  if (frames_ == 0) {
    abandon();
    throw std::runtime_error("video " + output_.string() + ": no frames were given");
  }
  ::close(pipe_fd_), pipe_fd_ = -1;  // end of input: ffmpeg flushes and writes the moov atom
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    const std::string msg = log_tail();
    abandon();
    throw std::runtime_error("video " + output_.string() + ": ffmpeg failed (" + how + "): " + msg);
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
