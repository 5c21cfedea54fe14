// Renders frames on a background thread, so that the simulation thread only copies a snapshot and goes on:
// snapshots wait in a bounded queue (submit() blocks only when the renderer has fallen that far behind,
// which bounds the memory), each is rendered, written as frames/frame_%05d.png and fed to the video.
#pragma once

#include <sched.h>
#include <sys/types.h>

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "io/states/frame_snapshot.h"
#include "render/frame_renderer.h"
#include "render/view.h"

namespace debrisbox {

class VideoEncoder;

class FrameWorker {
 public:
  using ViewChooser = std::function<View(const FrameSnapshot&)>;

  struct Options {
    std::size_t queue_capacity = 4;  // snapshots waiting at most
    int supersample = 1;             // FrameRenderer's supersampling (edges are smooth without it)
    bool fast_png = true;            // quicker, somewhat larger PNGs (see write_png)
    // libx264's preset. The encoder competes with the simulation for cores: for the 401 frames of
    // debris_flow.json (960x540), "ultrafast" took 1.1 s of CPU against 2.5 s for "veryfast" (and more for
    // ffmpeg's default "medium"), for a file 3.3 times as large (5.9 MB).
    std::string x264_preset = "ultrafast";
    int x264_threads = 0;            // 0: x264's default (see VideoEncoder)
    int first_index = 0;             // number of the first PNG (e.g. to continue a resumed run's frames)
    // Niceness of the worker thread, inherited by the threads it starts (llvmpipe's) and by ffmpeg: at 10 the
    // simulation keeps its core and rendering takes what is left; 0 keeps the caller's priority.
    int nice = 10;
    // When the process may use two CPUs or more: bind the creating thread (the simulation) to the CPU it
    // runs on, and the worker, with the threads and processes it starts, to the others, until finish() or
    // destruction restores the creator's CPUs. Unbound, the scheduler moved the simulation onto the
    // renderer's CPU whenever the worker woke it (docs/performance.md, "Rendering cost").
    bool bind_threads = true;
    // Called on the worker thread with each snapshot once its PNG is written, before the video gets it (e.g.
    // to archive it); an exception from it fails the worker like a rendering error.
    std::function<void(const FrameSnapshot&)> after_frame;
  };

  // Time spent by the worker and by the producer, for measuring the overhead of rendering.
  struct Stats {
    int frames = 0;
    double render_seconds = 0, png_seconds = 0, video_seconds = 0;  // worker thread
    double submit_wait_seconds = 0;  // producer blocked in submit() on a full queue
  };

  // Frames go to `output_dir`/frames/, the video to `video_path` (empty: no video). The frame size is that
  // of the first view the chooser returns (it is called on the worker thread, once per frame); every later
  // view must have the same size. The OSMesa context is created on the worker thread at the first frame.
  FrameWorker(std::filesystem::path output_dir, std::filesystem::path video_path, double fps, ViewChooser choose_view,
              RenderStyle style, Options options);
  FrameWorker(std::filesystem::path output_dir, std::filesystem::path video_path, double fps, ViewChooser choose_view,
              RenderStyle style);
  // Without finish(): drops the waiting snapshots, stops the thread and leaves no partial video.
  ~FrameWorker();
  FrameWorker(const FrameWorker&) = delete;
  FrameWorker& operator=(const FrameWorker&) = delete;

  // Queues a snapshot (blocks while the queue is full). Returns false, dropping it, once the worker has
  // failed: the error itself comes from finish(), so the caller need not check on every frame.
  bool submit(FrameSnapshot snapshot);

  // Blocks until every snapshot submitted so far is written (PNG, after_frame, video), or the worker failed:
  // a checkpoint's view of the frames is then complete.
  void wait_idle();

  // Renders what is queued, joins the thread and closes the video. Rethrows the worker's first exception.
  // Idempotent (later calls do nothing).
  void finish();

  bool failed() const;
  Stats stats() const;  // complete after finish()
  std::filesystem::path frame_path(int index) const { return frame_file(output_dir_, index); }
  static std::filesystem::path frame_file(const std::filesystem::path& output_dir, int index);  // .../frames/frame_00042.png
  // Frames already in output_dir/frames are overwritten by number, never deleted: a shorter re-render
  // into the same folder leaves the old higher-numbered files.

 private:
  // What the worker thread writes to, made at its first frame.
  struct Outputs {
    std::unique_ptr<FrameRenderer> renderer;
    std::unique_ptr<VideoEncoder> video;
    Outputs();
    ~Outputs();
  };
  enum class Next { frame, drained, abandoned };
  void run();
  void enter_worker_thread();
  Next take(FrameSnapshot& snap);
  void write_frame(const FrameSnapshot& snap, int index, Outputs& out);
  void close_outputs(Outputs& out, int written);

  std::filesystem::path output_dir_, video_path_;
  double fps_;
  ViewChooser choose_view_;
  RenderStyle style_;
  Options options_;

  mutable std::mutex mutex_;
  std::condition_variable not_empty_, not_full_, idle_;
  int submitted_ = 0;
  std::deque<FrameSnapshot> queue_;
  bool closing_ = false;   // no more snapshots: finish the queue
  bool abandon_ = false;   // destructor without finish(): drop the queue
  bool finished_ = false;
  std::exception_ptr error_;
  Stats stats_;
  void unbind_caller() noexcept;

  // bind_threads: the creator's thread id and CPUs before binding, and the CPUs left to the worker.
  pid_t caller_tid_ = 0;
  cpu_set_t caller_cpus_{}, worker_cpus_{};
  bool bound_ = false;
  std::thread thread_;
};

}  // namespace debrisbox
