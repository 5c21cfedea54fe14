// Frames of a run: every 1/fps of simulated time the state is copied into a FrameSnapshot (the only thing
// the renderer ever sees) and handed to the renderer's worker thread, which writes frames/*.png, the MP4,
// and appends the snapshot to snapshots.bin (snapshot_archive.h) so that `debrisbox render` can draw it
// again with other options.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "app/snapshot_archive.h"
#include "render/frame_worker.h"
#include "render/radius_classes.h"
#include "render/snapshot.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

FrameSnapshot make_frame_snapshot(const Simulation& sim, const RadiusClasses& classes);

RenderStyle frame_style(const FrameSettings& f, const RadiusClasses& classes);
FrameWorker::ViewChooser frame_view(const FrameSettings& f, Vec2d front_direction);

class FrameOutput {
 public:
  // `boulder_radius`: the generator's boulders get their own colour class (0: none). `provenance` heads
  // snapshots.bin.
  FrameOutput(const Scene& scene, const std::filesystem::path& out_dir, Vec2d front_direction, double boulder_radius,
              const std::string& provenance);
  ~FrameOutput();
  // Called after every step with the steps since the run's time origin.
  void maybe_capture(const Simulation& sim, std::int64_t steps);
  // Joins the worker, closes the video and commits snapshots.bin; returns the worker's timings.
  FrameWorker::Stats finish();
  std::filesystem::path video() const { return video_; }

 private:
  std::filesystem::path video_;
  std::int64_t every_ = 1;
  std::unique_ptr<SnapshotArchiveWriter> archive_;  // written by the worker thread until finish()
  RadiusClasses classes_;
  std::unique_ptr<FrameWorker> worker_;
};

}  // namespace debrisbox
