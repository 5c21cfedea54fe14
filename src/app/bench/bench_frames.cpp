#include "app/bench/bench_frames.h"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "render/frame_renderer.h"
#include "render/png_writer.h"
#include "render/radius_classes.h"
#include "render/video_encoder.h"
#include "render/view.h"
#include "render/yuv420.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A front close-up like debris_flow.json's: 1000 log-normal disks (median 0.3 m) and 5 boulders in a
// 150 m window, most of it empty above the flow, over a bed with a bump every 60 m (1 m elements, 600 m).
FrameSnapshot front_snapshot() {
  FrameSnapshot s;
  s.time = 7.0;
  std::mt19937 rng(11);
  std::lognormal_distribution<double> radius(std::log(0.3), 0.25);
  std::uniform_real_distribution<double> u(0, 1);
  RadiusClasses classes;
  classes.boulder_radius = 1.0;
  auto bed = [](double x) { return 3.0 * std::max(0.0, 1 - std::abs(std::fmod(x, 60.0) - 30) / 10); };
  for (int i = 0; i < 1005; ++i) {
    const double r = i < 5 ? 1.0 : std::clamp(radius(rng), 0.15, 0.6);
    const double x = 150 * std::pow(u(rng), 0.7), depth = 12 * (1 - x / 160) * u(rng);
    s.disks.push_back({x, bed(x) + r + depth, r, 20 + 10 * u(rng), u(rng) - 0.5, classes.classify(r)});
  }
  for (int k = -200; k < 400; ++k) s.segments.push_back({1.0 * k, bed(k), 1.0 * (k + 1), bed(k + 1)});
  return s;
}

double children_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// CPU time of the calling thread: what a stage costs the frame worker, without the waits (a full pipe)
// or another process's share of the core.
double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Mean CPU seconds per call of f, repeated for at least min_seconds of wall time (and 5 calls).
double per_call(double min_seconds, const std::function<void()>& f) {
  f();  // warm-up: shader compilation, glyph cache, first allocations
  int n = 0;
  const auto t0 = Clock::now();
  const double c0 = thread_cpu_seconds();
  while (n < 5 || std::chrono::duration<double>(Clock::now() - t0).count() < min_seconds) {
    f();
    ++n;
  }
  return (thread_cpu_seconds() - c0) / n;
}

}  // namespace

void bench_frames(double min_seconds) {
  draw_on_calling_thread();  // as the frame worker draws
  const FrameSnapshot snap = front_snapshot();
  const fs::path dir = fs::temp_directory_path() / ("debrisbox_bench_frames_" + std::to_string(::getpid()));
  std::printf("frames: CPU ms per frame of each stage, 1005 disks in a 150 m front close-up\n");
  std::printf("%-10s %9s %9s %9s %9s %9s %9s %11s\n", "size", "drawing", "PNG", "I420", "video", "ffmpeg", "all",
              "frames/s");
  RenderStyle style;
  for (const auto& size : {std::pair{640, 360}, {854, 480}, {960, 540}, {1280, 720}}) {
    const int w = size.first, h = size.second;  // (lambdas capturing structured bindings need clang >= 16)
    FrameRenderer renderer(w, h);
    const View view = fit_view(0, -5, 150, 80, w, h, 0.0, 0.0);
    std::vector<std::uint8_t> yuv;
    const std::vector<std::uint8_t>* rgb = nullptr;
    const double draw = per_call(min_seconds / 4, [&] { rgb = &renderer.draw(snap, view, style); });
    const double png = per_call(min_seconds / 4, [&] { write_png(dir / "f.png", w, h, *rgb, true, false); });
    const double i420 = per_call(min_seconds / 4, [&] { rgb_to_i420(rgb->data(), w, h, yuv); });
    // The video path: this side's conversion and pipe writes (wall time), and ffmpeg's own CPU time (x264
    // ultrafast, as during a run) from the kernel's account of the finished child.
    double video = 0, ffmpeg = 0;
    if (VideoEncoder::on_path("ffmpeg")) {
      const int frames = 200;
      const double cpu0 = children_cpu_seconds();
      VideoEncoder enc(dir / "v.mp4", w, h, 20, "ultrafast");
      const double c0 = thread_cpu_seconds();
      for (int i = 0; i < frames; ++i) enc.add_frame(*rgb);
      video = (thread_cpu_seconds() - c0) / frames;
      enc.close();
      ffmpeg = (children_cpu_seconds() - cpu0) / frames;
    }
    const double all = draw + png + video + ffmpeg;
    std::printf("%4dx%-5d %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %11.0f\n", w, h, 1e3 * draw, 1e3 * png, 1e3 * i420,
                1e3 * video, 1e3 * ffmpeg, 1e3 * all, 1.0 / all);
    std::fflush(stdout);
  }
  std::printf("(video: I420 and the pipe, this side; ffmpeg: its CPU time; all: their sum, the CPU a frame takes)\n");
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace debrisbox
