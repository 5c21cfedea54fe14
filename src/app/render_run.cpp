#include "app/render_run.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/frame_output.h"
#include "app/snapshot_archive.h"
#include "app/run_scene.h"
#include "io/atomic_file.h"
#include "scene/load_scene.h"

namespace debrisbox {

namespace fs = std::filesystem;

int render_command(const RenderOptions& o) {
  const fs::path run(o.run_dir);
  FrameSettings f;
  // Radius classes were fixed when the run saved its snapshots; only their labels are needed here.
  RadiusClasses classes;
  std::int64_t frame_count = 0;
  std::string name = "render";
  Vec2d dir{1.0, 0.0};
  try {
    // A damaged summary.json must be bad input, not a crash: nesting is limited (printing or copying a deeply
    // nested value recurses once per level), and every element is read with at().
    const auto summary = nlohmann::json::parse(read_file(run / "summary.json"), [](int depth, auto, auto&) {
      if (depth > 64) throw std::runtime_error("summary.json: nested deeper than 64 levels");
      return true;
    });
    name = summary.at("scene").at("name").get<std::string>();
    // Start from the settings the run was made with, then apply the options.
    const auto& settings = summary.at("settings");
    if (settings.contains("analysis") && settings["analysis"].contains("flow_direction")) {
      dir = {settings.at("analysis").at("flow_direction").at(0), settings.at("analysis").at("flow_direction").at(1)};
    } else if (settings.contains("output") && settings["output"].contains("front_direction")) {
      dir = {settings.at("output").at("front_direction").at(0), settings.at("output").at("front_direction").at(1)};
    }
    // The run's own frame settings (its effective scene, validated as a scene's), if it had frames.
    const auto& out = settings.value("output", nlohmann::json::object());
    if (out.contains("frames")) f = frame_settings_from_json(out, (run / "summary.json").string());
    // A first pass reads the whole file, so that a damaged one is bad input before anything is drawn.
    SnapshotArchiveReader reader(run / "snapshots.bin");
    int top = 0;
    double boulder = 0.0;
    while (const auto s = reader.next()) {
      for (const FrameDisk& d : s->disks) {
        if (d.radius_class > top || (d.radius_class == top && d.r > boulder)) boulder = d.r;
        top = std::max(top, d.radius_class);
      }
      ++frame_count;
    }
    if (top > static_cast<int>(classes.upper.size())) classes.boulder_radius = boulder;
    if (frame_count == 0) throw std::runtime_error((run / "snapshots.bin").string() + " holds no frames");
  } catch (const std::exception& e) {
    std::cerr << "error: " << o.run_dir << ": " << e.what()
              << " (render needs a finished run whose scene asked for frames)\n";
    return kExitBadInput;
  }
  if (o.colour) {
    if (*o.colour != "radius" && *o.colour != "speed") {
      std::cerr << "error: --colour: expected radius or speed, found " << *o.colour << "\n";
      return kExitBadInput;
    }
    f.colour_by_speed = *o.colour == "speed";
  }
  if (o.view) {
    if (*o.view == "front") f.view = FrameSettings::View::front;
    else if (*o.view == "domain") f.view = FrameSettings::View::domain;
    else {
      std::cerr << "error: --view: expected front or domain, found " << *o.view << "\n";
      return kExitBadInput;
    }
  }
  if (o.fps) f.fps = *o.fps;
  if (o.front_width) f.front_width = *o.front_width;
  if (o.rotation) f.rotation = *o.rotation;
  if (o.width) f.width = *o.width;
  if (o.height) f.height = *o.height;
  if (f.width % 2 || f.height % 2 || f.width < 16 || f.height < 16) {
    std::cerr << "error: --width/--height: expected even sizes of at least 16 pixels, found " << f.width << "x"
              << f.height << "\n";
    return kExitBadInput;
  }
  f.velocity_vectors = f.velocity_vectors || o.velocity_vectors;
  f.force_vectors = f.force_vectors || o.force_vectors;
  const fs::path out = o.output_dir.empty() ? run / "render" : fs::path(o.output_dir);
  try {
    // Nothing else runs: the worker may use every core, and a slower x264 preset makes a smaller video.
    FrameWorker::Options options;
    options.nice = 0;
    options.bind_threads = false;
    options.x264_preset = "veryfast";
    FrameWorker worker(out, out / (name + ".mp4"), f.fps, frame_view(f, dir), frame_style(f, classes), options);
    SnapshotArchiveReader reader(run / "snapshots.bin");
    while (auto s = reader.next()) worker.submit(std::move(*s));
    worker.finish();
    const FrameWorker::Stats st = worker.stats();
    const double per = 1000.0 / std::max(1, st.frames);
    std::printf("%d frames and %s (per frame: drawing %.1f ms, PNG %.1f ms, video %.1f ms)\n", st.frames,
                (out / (name + ".mp4")).string().c_str(), st.render_seconds * per, st.png_seconds * per,
                st.video_seconds * per);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace debrisbox
