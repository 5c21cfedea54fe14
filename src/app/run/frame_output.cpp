#include "app/run/frame_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <sched.h>

#include <chrono>
#include <iostream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "render/png_writer.h"
#include "render/radius_classes.h"
#include "render/video_encoder.h"
#include "render/view.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// x264's threads, the same for the live stream and for a resumed run's re-encoding (so both give the same
// bytes): the CPUs the frame worker gets, which are all but the simulation's.
int video_threads() {
  cpu_set_t cpus;
  if (sched_getaffinity(0, sizeof cpus, &cpus) != 0) return 1;
  return std::max(1, CPU_COUNT(&cpus) - 1);
}

}  // namespace

RadiusClasses scene_radius_classes(const Scene& scene, double boulder_radius) {
  RadiusClasses classes;
  // Log-normal radii are clipped below the boulders, so the boulder class holds the boulders alone.
  classes.boulder_radius = boulder_radius;
  classes.upper = scene.output.frames ? scene.output.frames->radius_classes : FrameSettings{}.radius_classes;
  return classes;
}

FrameSnapshot make_frame_snapshot(const Simulation& sim, const RadiusClasses& classes) {
  FrameSnapshot f;
  f.time = sim.time();
  const ParticleState& s = sim.state();
  f.disks.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i]) continue;
    f.disks.push_back({s.x[i], s.y[i], s.radius[i], s.vx[i], s.vy[i], classes.classify(s.radius[i])});
  }
  const std::vector<WallSegment>& segs = sim.segments();
  for (std::size_t k = 0; k < segs.size(); ++k) {
    f.segments.push_back({segs[k].ax, segs[k].ay, segs[k].bx(), segs[k].by(), sim.segment_force_x()[k],
                          sim.segment_force_y()[k]});
  }
  return f;
}

RenderStyle frame_style(const FrameSettings& f, const RadiusClasses& classes) {
  RenderStyle st;
  st.class_labels = classes.labels();
  st.colour = f.colour_by_speed ? RenderStyle::Colour::speed : RenderStyle::Colour::radius_class;
  st.velocity_vectors = f.velocity_vectors;
  st.force_vectors = f.force_vectors;
  return st;
}

FrameWorker::ViewChooser frame_view(const FrameSettings& f, Vec2d dir) {
  const double rotation = f.rotation * M_PI / 180.0;
  switch (f.view) {
    case FrameSettings::View::front:
      // The front is the 97th percentile along the flow, not the single furthest grain: one grain flung
      // far ahead must not drag the close-up away from the flow. It sits at three quarters of the width.
      return [f, dir, rotation](const FrameSnapshot& s) {
        View v{0, 0, f.front_width, f.width, f.height, rotation};
        if (s.disks.empty()) return v;
        std::vector<double> along;
        for (const FrameDisk& d : s.disks) along.push_back(d.x * dir.x + d.y * dir.y);
        std::sort(along.begin(), along.end());
        const double front = along[static_cast<std::size_t>(0.97 * static_cast<double>(along.size() - 1))];
        std::vector<double> across;
        for (const FrameDisk& d : s.disks) {
          const double a = d.x * dir.x + d.y * dir.y;
          if (a >= front - 0.75 * f.front_width && a <= front) across.push_back(-d.x * dir.y + d.y * dir.x);
        }
        std::sort(across.begin(), across.end());
        const double mid = across.empty() ? 0.0 : across[across.size() / 2];
        const double c = front - 0.25 * f.front_width;
        v.cx = c * dir.x - mid * dir.y;
        v.cy = c * dir.y + mid * dir.x;
        return v;
      };
    case FrameSettings::View::window:
      return [f, rotation](const FrameSnapshot&) {
        return fit_view(f.window_min.x, f.window_min.y, f.window_max.x, f.window_max.y, f.width, f.height, 0.0,
                        rotation);
      };
    case FrameSettings::View::domain:
      break;
  }
  return [f, rotation](const FrameSnapshot& s) { return whole_domain_view(s, f.width, f.height, 0.05, rotation); };
}

FrameOutput::FrameOutput(const Scene& scene, fs::path out_dir, Vec2d dir, double boulder_radius,
                         std::string provenance, fs::path resumed_from)
    : out_dir_(std::move(out_dir)),
      resumed_from_(std::move(resumed_from)),
      provenance_(std::move(provenance)),
      settings_(*scene.output.frames),
      front_direction_(dir),
      classes_(scene_radius_classes(scene, boulder_radius)) {
  every_ = std::max<std::int64_t>(1, std::llround(1.0 / (settings_.fps * scene.time.dt)));
  video_ = settings_.video ? out_dir_ / (scene.name + ".mp4") : fs::path();
}

FrameOutput::~FrameOutput() = default;

void FrameOutput::on_start(const Simulation& sim) {
  archive_ = std::make_unique<SnapshotArchiveWriter>(out_dir_ / "snapshots.bin", provenance_);
  capture(sim);
}

void FrameOutput::on_step(const Simulation& sim) {
  if (sim.steps() % every_ == 0) capture(sim);
}

void FrameOutput::capture(const Simulation& sim) {
  if (!error_.empty() || !archive_) return;
  if (!worker_) {
    FrameWorker::Options options;
    options.queue_capacity = 16;
    options.first_index = static_cast<int>(frames_);
    options.x264_threads = video_threads();
    options.after_frame = [archive = archive_.get()](const FrameSnapshot& s) { archive->append(s); };
    // A resumed run has only part of the frames in its stream: its video is encoded from the PNGs at the end.
    const fs::path live_video = first_frame_ == 0 ? video_ : fs::path();
    worker_ = std::make_unique<FrameWorker>(out_dir_, live_video, settings_.fps, frame_view(settings_, front_direction_),
                                            frame_style(settings_, classes_), options);
  }
  worker_->submit(make_frame_snapshot(sim, classes_));
  ++frames_;
}

void FrameOutput::fail(const std::string& why) {
  error_ = why;
  std::cerr << "warning: frames or video failed: " << why << "\n";
}

// Waits for the worker to have written every frame so far, and makes them and snapshots.bin durable.
void FrameOutput::catch_up() {
  if (!error_.empty() || !archive_) return;
  if (worker_) {
    worker_->wait_idle();
    if (worker_->failed()) {
      try {
        worker_->finish();
      } catch (const std::exception& e) {
        fail(e.what());
      }
      return;
    }
    if (frames_ > 0) flush_file_system(out_dir_ / "frames");
  }
  archived_ = archive_->sync();
}

namespace {

// The video of frames 0 .. count-1 from their PNGs (lossless, so the same pictures the live stream had, and
// with the same encoder settings the same bytes).
void encode_video_from_frames(const fs::path& out_dir, std::int64_t count, const fs::path& video, double fps) {
  std::unique_ptr<VideoEncoder> encoder;
  for (std::int64_t k = 0; k < count; ++k) {
    const RgbImage image = read_png(FrameWorker::frame_file(out_dir, static_cast<int>(k)));
    if (!encoder) {
      encoder = std::make_unique<VideoEncoder>(video, image.width, image.height, fps, "ultrafast", video_threads());
    }
    encoder->add_frame(image.rgb);
  }
  if (encoder) encoder->close();
}

// Frames numbered `count` or more, left by an earlier, longer run into the same folder.
void remove_stale_frames(const fs::path& out_dir, std::int64_t count) {
  std::error_code ec;
  for (std::int64_t k = count;; ++k) {
    if (!fs::remove(FrameWorker::frame_file(out_dir, static_cast<int>(k)), ec)) break;
  }
}

}  // namespace

void FrameOutput::finish() {
  const auto t0 = std::chrono::steady_clock::now();
  if (worker_) {
    worker_->finish();
    stats_ = worker_->stats();
  }
  archived_ = archive_->commit();
  if (first_frame_ > 0 && !video_.empty()) encode_video_from_frames(out_dir_, frames_, video_, settings_.fps);
  remove_stale_frames(out_dir_, frames_);
  if (frames_ > first_frame_) flush_file_system(out_dir_ / "frames");
  drain_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void FrameOutput::write_files(const Simulation&, Stage stage) {
  if (stage == Stage::checkpoint) return catch_up();
  if (!error_.empty() || !archive_) return;
  try {
    finish();
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void FrameOutput::summarise(const Simulation&, nlohmann::json& summary, nlohmann::json& process) const {
  if (!error_.empty()) {
    summary["frames"] = {{"error", error_}};
    return;
  }
  summary["frames"] = {{"frames", frames_}, {"video", video_.string()}};
  process["frames"] = {{"frames_drawn", stats_.frames},
                       {"render_seconds", stats_.render_seconds},
                       {"png_seconds", stats_.png_seconds},
                       {"video_seconds", stats_.video_seconds},
                       {"simulation_blocked_seconds", stats_.submit_wait_seconds},
                       {"drain_seconds", drain_seconds_}};
}

void FrameOutput::save(BinaryWriter& out) const {
  out.u64(static_cast<std::uint64_t>(frames_));
  out.u64(static_cast<std::uint64_t>(archived_.frames));
  out.u64(archived_.walls);
  out.u64(archived_.file.length);
  out.u64(archived_.file.hash);
  out.str(error_);
}

void FrameOutput::restore(BinaryReader& in) {
  frames_ = static_cast<std::int64_t>(in.u64());
  archived_.frames = static_cast<std::int64_t>(in.u64());
  archived_.walls = in.u64();
  archived_.file.length = in.u64();
  archived_.file.hash = in.u64();
  error_ = in.str();
  first_frame_ = frames_;
  if (!error_.empty()) return;  // frames had already failed: the run goes on without them
  if (archived_.frames != frames_) throw std::runtime_error("frames: the checkpoint's snapshots.bin point is inconsistent");
  try {
    archive_ = std::make_unique<SnapshotArchiveWriter>(out_dir_ / "snapshots.bin", provenance_, archived_,
                                                       archive_sources());
    copy_earlier_frames();
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) +
                             "\n(the frames before the checkpoint are needed to continue them: resume in the run's "
                             "own folder, or with --no-render to continue without frames)");
  }
}

// Where the bytes of snapshots.bin up to the checkpoint may be: this run's partial or finished file, then
// those of the run folder the checkpoint came from.
std::vector<fs::path> FrameOutput::archive_sources() const {
  const fs::path file = out_dir_ / "snapshots.bin";
  std::vector<fs::path> sources = {PartialFile::partial_path(file), file};
  std::error_code ec;
  if (!resumed_from_.empty() && !fs::equivalent(resumed_from_, out_dir_, ec)) {
    const fs::path theirs = resumed_from_ / "snapshots.bin";
    sources.push_back(PartialFile::partial_path(theirs));
    sources.push_back(theirs);
  }
  return sources;
}

// A run resumed into another folder than the checkpoint's takes the frames before the checkpoint along.
void FrameOutput::copy_earlier_frames() const {
  std::error_code ec;
  if (resumed_from_.empty() || fs::equivalent(resumed_from_, out_dir_, ec)) return;
  fs::create_directories(out_dir_ / "frames");
  for (std::int64_t k = 0; k < frames_; ++k) {
    const fs::path from = FrameWorker::frame_file(resumed_from_, static_cast<int>(k));
    if (!fs::copy_file(from, FrameWorker::frame_file(out_dir_, static_cast<int>(k)), fs::copy_options::overwrite_existing,
                       ec)) {
      throw std::runtime_error("cannot copy " + from.string() + ": " + ec.message());
    }
  }
}

}  // namespace debrisbox
