#include "app/render/render_run.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/exit_status.h"
#include "app/run/frame_output.h"
#include "io/atomic_file.h"
#include "io/states/snapshot_archive.h"
#include "scene/load_scene.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// What a finished run says about its frames: its name, flow direction, frame settings, radius classes.
struct SavedRun {
  std::string name = "render";
  Vec2d direction{1.0, 0.0};
  FrameSettings frames;
  RadiusClasses classes;  // fixed when the run saved its snapshots; only their labels are needed here
};

// The run's summary.json and snapshots.bin, read whole first, so that a damaged file is bad input before
// anything is drawn. Throws std::runtime_error.
SavedRun read_saved_run(const fs::path& run) {
  SavedRun saved;
  // A damaged summary.json must be bad input, not a crash: nesting is limited (printing or copying a deeply
  // nested value recurses once per level), and every element is read with at().
  const auto summary = nlohmann::json::parse(read_file(run / "summary.json"), [](int depth, auto, auto&) {
    if (depth > 64) throw std::runtime_error("summary.json: nested deeper than 64 levels");
    return true;
  });
  saved.name = summary.at("scene").at("name").get<std::string>();
  // Start from the settings the run was made with.
  const auto& settings = summary.at("settings");
  if (settings.contains("analysis") && settings["analysis"].contains("flow_direction")) {
    saved.direction = {settings.at("analysis").at("flow_direction").at(0),
                       settings.at("analysis").at("flow_direction").at(1)};
  } else if (settings.contains("output") && settings["output"].contains("front_direction")) {
    saved.direction = {settings.at("output").at("front_direction").at(0),
                       settings.at("output").at("front_direction").at(1)};
  }
  // The run's own frame settings (its effective scene, validated as a scene's), if it had frames.
  const auto& out = settings.value("output", nlohmann::json::object());
  if (out.contains("frames")) saved.frames = frame_settings_from_json(out, (run / "summary.json").string());
  saved.classes.upper = saved.frames.radius_classes;
  SnapshotArchiveReader reader(run / "snapshots.bin");
  int top = 0;
  double boulder = 0.0;
  std::int64_t frame_count = 0;
  while (const auto s = reader.next()) {
    for (const FrameDisk& d : s->disks) {
      if (d.radius_class > top || (d.radius_class == top && d.r > boulder)) boulder = d.r;
      top = std::max(top, d.radius_class);
    }
    ++frame_count;
  }
  if (top > static_cast<int>(saved.classes.upper.size())) saved.classes.boulder_radius = boulder;
  if (frame_count == 0) throw std::runtime_error((run / "snapshots.bin").string() + " holds no frames");
  return saved;
}

// The command line's changes to the run's frame settings; an error message, or empty.
std::string apply_options(const RenderOptions& o, FrameSettings& f) {
  if (o.colour) {
    if (*o.colour != "radius" && *o.colour != "speed") return "--colour: expected radius or speed, found " + *o.colour;
    f.colour_by_speed = *o.colour == "speed";
  }
  if (o.view) {
    if (*o.view == "front") f.view = FrameSettings::View::front;
    else if (*o.view == "domain") f.view = FrameSettings::View::domain;
    else return "--view: expected front or domain, found " + *o.view;
  }
  if (o.fps) f.fps = *o.fps;
  if (o.front_width) f.front_width = *o.front_width;
  if (o.rotation) f.rotation = *o.rotation;
  if (o.width) f.width = *o.width;
  if (o.height) f.height = *o.height;
  if (f.width % 2 || f.height % 2 || f.width < 16 || f.height < 16) {
    return "--width/--height: expected even sizes of at least 16 pixels, found " + std::to_string(f.width) + "x" +
           std::to_string(f.height);
  }
  f.velocity_vectors = f.velocity_vectors || o.velocity_vectors;
  f.force_vectors = f.force_vectors || o.force_vectors;
  return {};
}

// Every saved frame drawn again into `out`, with its video; prints what a frame cost.
void draw_again(const fs::path& run, const fs::path& out, const SavedRun& saved, const FrameSettings& f) {
  // Nothing else runs: the worker may use every core, and a slower x264 preset makes a smaller video.
  FrameWorker::Options options;
  options.nice = 0;
  options.bind_threads = false;
  options.x264_preset = "veryfast";
  const fs::path video = out / (saved.name + ".mp4");
  FrameWorker worker(out, video, f.fps, frame_view(f, saved.direction), frame_style(f, saved.classes), options);
  SnapshotArchiveReader reader(run / "snapshots.bin");
  while (auto s = reader.next()) worker.submit(std::move(*s));
  worker.finish();
  const FrameWorker::Stats st = worker.stats();
  const double per = 1000.0 / std::max(1, st.frames);
  std::printf("%d frames and %s (per frame: drawing %.1f ms, PNG %.1f ms, video %.1f ms)\n", st.frames,
              video.string().c_str(), st.render_seconds * per, st.png_seconds * per, st.video_seconds * per);
}

}  // namespace

int render_command(const RenderOptions& o) {
  const fs::path run(o.run_dir);
  SavedRun saved;
  try {
    saved = read_saved_run(run);
  } catch (const std::exception& e) {
    std::cerr << "error: " << o.run_dir << ": " << e.what()
              << " (render needs a finished run whose scene asked for frames)\n";
    return kExitBadInput;
  }
  FrameSettings f = saved.frames;
  if (const std::string bad = apply_options(o, f); !bad.empty()) {
    std::cerr << "error: " << bad << "\n";
    return kExitBadInput;
  }
  try {
    draw_again(run, o.output_dir.empty() ? run / "render" : fs::path(o.output_dir), saved, f);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace debrisbox
