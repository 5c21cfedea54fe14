// Frames of a run: every 1/fps of simulated time the state is copied into a FrameSnapshot (the only thing
// the renderer ever sees), kept for snapshots.bin so that `debrisbox render` can draw it again with other
// options, and handed to the renderer's worker thread, which writes frames/*.png and the MP4.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "render/frame_worker.h"
#include "render/radius_classes.h"
#include "render/snapshot.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

FrameSnapshot make_frame_snapshot(const Simulation& sim, const RadiusClasses& classes);
// All frames of a run in one file (snapshots.bin), written once at the end.
void write_frame_snapshots(const std::filesystem::path& path, const std::vector<FrameSnapshot>& frames);
std::vector<FrameSnapshot> read_frame_snapshots(const std::filesystem::path& path);

RenderStyle frame_style(const FrameSettings& f, const RadiusClasses& classes);
FrameWorker::ViewChooser frame_view(const FrameSettings& f, Vec2d front_direction);

class FrameOutput {
 public:
  // `boulder_radius`: the generator's boulders get their own colour class (0: none).
  FrameOutput(const Scene& scene, const std::filesystem::path& out_dir, Vec2d front_direction, double boulder_radius);
  ~FrameOutput();
  // Called after every step with the steps since the run's time origin.
  void maybe_capture(const Simulation& sim, std::int64_t steps);
  // Joins the worker and closes the video; returns the worker's timings.
  FrameWorker::Stats finish();
  std::filesystem::path video() const { return video_; }

 private:
  std::filesystem::path dir_, video_;
  std::int64_t every_ = 1;
  std::vector<FrameSnapshot> saved_;
  RadiusClasses classes_;
  std::unique_ptr<FrameWorker> worker_;
};

}  // namespace debrisbox
