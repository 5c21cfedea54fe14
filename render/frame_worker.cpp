#include "render/frame_worker.h"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "io/atomic_file.h"
#include "render/png_writer.h"
#include "render/video_encoder.h"

namespace debrisbox {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

FrameWorker::FrameWorker(std::filesystem::path output_dir, std::filesystem::path video_path, double fps,
                         ViewChooser choose_view, RenderStyle style)
    : FrameWorker(std::move(output_dir), std::move(video_path), fps, std::move(choose_view), std::move(style),
                  Options{}) {}

FrameWorker::FrameWorker(std::filesystem::path output_dir, std::filesystem::path video_path, double fps,
                         ViewChooser choose_view, RenderStyle style, Options options)
    : output_dir_(std::move(output_dir)),
      video_path_(std::move(video_path)),
      fps_(fps),
      choose_view_(std::move(choose_view)),
      style_(std::move(style)),
      options_(options) {
  if (!choose_view_) throw std::invalid_argument("FrameWorker: no view chooser");
  if (!(fps_ > 0)) throw std::invalid_argument("FrameWorker: frame rate must be > 0");
  if (options_.queue_capacity == 0) options_.queue_capacity = 1;
  draw_on_calling_thread();  // here, before this worker's thread (or any other of debrisbox's) exists
  if (options_.bind_threads) {
    caller_tid_ = ::gettid();
    const int cpu = sched_getcpu();
    if (cpu >= 0 && sched_getaffinity(0, sizeof caller_cpus_, &caller_cpus_) == 0 &&
        CPU_ISSET(cpu, &caller_cpus_) && CPU_COUNT(&caller_cpus_) > 1) {
      worker_cpus_ = caller_cpus_;
      CPU_CLR(cpu, &worker_cpus_);
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      bound_ = sched_setaffinity(0, sizeof one, &one) == 0;
    }
  }
  try {
    thread_ = std::thread([this] { run(); });
  } catch (...) {
    unbind_caller();
    throw;
  }
}

void FrameWorker::unbind_caller() noexcept {
  if (!bound_) return;
  sched_setaffinity(caller_tid_, sizeof caller_cpus_, &caller_cpus_);
  bound_ = false;
}

FrameWorker::~FrameWorker() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    if (!finished_) abandon_ = true;
    queue_.clear();
  }
  not_empty_.notify_all();
  not_full_.notify_all();
  if (thread_.joinable()) thread_.join();
  unbind_caller();
}

std::filesystem::path FrameWorker::frame_file(const std::filesystem::path& output_dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return output_dir / "frames" / name;
}

bool FrameWorker::submit(FrameSnapshot snapshot) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_);
  not_full_.wait(lock, [&] { return queue_.size() < options_.queue_capacity || error_ || closing_; });
  stats_.submit_wait_seconds += seconds_since(t0);
  if (error_ || closing_) return false;
  queue_.push_back(std::move(snapshot));
  ++submitted_;
  lock.unlock();
  not_empty_.notify_one();
  return true;
}

bool FrameWorker::failed() const {
  std::lock_guard lock(mutex_);
  return error_ != nullptr;
}

FrameWorker::Stats FrameWorker::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void FrameWorker::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return stats_.frames >= submitted_ || error_ || finished_; });
}

void FrameWorker::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    closing_ = true;
  }
  not_empty_.notify_all();
  if (thread_.joinable()) thread_.join();
  unbind_caller();
  std::exception_ptr error;
  {
    std::lock_guard lock(mutex_);
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

FrameWorker::Outputs::Outputs() = default;
FrameWorker::Outputs::~Outputs() = default;

// Names the thread and gives it its CPUs and priority.
void FrameWorker::enter_worker_thread() {
  pthread_setname_np(pthread_self(), "frames");  // as top and perf show it
  // The thread started on the creator's CPU (threads inherit their creator's); it and all it starts move
  // to the others.
  if (bound_) sched_setaffinity(0, sizeof worker_cpus_, &worker_cpus_);
  // Linux keeps a niceness per thread (setpriority with this thread's id changes only this thread); a
  // failure (e.g. a lower niceness without the right) leaves the priority as it was.
  if (options_.nice != 0) ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), options_.nice);
}

FrameWorker::Next FrameWorker::take(FrameSnapshot& snap) {
  {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (abandon_) return Next::abandoned;
    if (queue_.empty()) return Next::drained;  // closing and drained
    snap = std::move(queue_.front());
    queue_.pop_front();
  }
  not_full_.notify_one();
  return Next::frame;
}

// Draws frame `index`, writes its PNG, hands it to after_frame and the video. The renderer and the encoder
// are made at the first frame, whose view fixes the size.
void FrameWorker::write_frame(const FrameSnapshot& snap, int index, Outputs& out) {
  auto t0 = std::chrono::steady_clock::now();
  const View view = choose_view_(snap);
  if (!out.renderer) {
    out.renderer = std::make_unique<FrameRenderer>(view.width_px, view.height_px, options_.supersample);
    std::filesystem::create_directories(output_dir_ / "frames");
    if (!video_path_.empty()) {
      out.video = std::make_unique<VideoEncoder>(video_path_, view.width_px, view.height_px, fps_,
                                                 options_.x264_preset, options_.x264_threads);
    }
  }
  const std::vector<std::uint8_t>& rgb = out.renderer->draw(snap, view, style_);
  const double t_render = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  // Renamed into place at once, made durable all together at the end (see write_png).
  write_png(frame_path(options_.first_index + index), view.width_px, view.height_px, rgb, options_.fast_png, false);
  const double t_png = seconds_since(t0);

  if (options_.after_frame) options_.after_frame(snap);
  t0 = std::chrono::steady_clock::now();
  if (out.video) out.video->add_frame(rgb);
  const double t_video = seconds_since(t0);
  std::lock_guard lock(mutex_);
  stats_.frames = index + 1;
  stats_.render_seconds += t_render;
  stats_.png_seconds += t_png;
  stats_.video_seconds += t_video;
  idle_.notify_all();
}

// The end of the stream: the video closed, the frames made durable together.
void FrameWorker::close_outputs(Outputs& out, int written) {
  if (out.video) {
    const auto t0 = std::chrono::steady_clock::now();
    out.video->close();
    std::lock_guard lock(mutex_);
    stats_.video_seconds += seconds_since(t0);
  }
  if (written > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    flush_file_system(output_dir_ / "frames");
    std::lock_guard lock(mutex_);
    stats_.png_seconds += seconds_since(t0);
  }
}

void FrameWorker::run() {
  enter_worker_thread();
  // Owned by this thread: the OSMesa context is made current here, and an encoder left without close()
  // (failure, abandon) removes its partial file when it goes out of scope.
  Outputs out;
  int written = 0;
  try {
    FrameSnapshot snap;
    Next next;
    while ((next = take(snap)) == Next::frame) write_frame(snap, written++, out);
    if (next == Next::abandoned) return;
    close_outputs(out, written);
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    queue_.clear();
  }
  not_full_.notify_all();  // a producer blocked on a full queue sees the failure
  idle_.notify_all();
}

}  // namespace debrisbox
