// Frames of a run: every 1/fps of simulated time the state is copied into a FrameSnapshot (the only thing
// the renderer ever sees) and handed to the renderer's worker thread, which writes frames/*.png, the MP4,
// and appends the snapshot to snapshots.bin (snapshot_archive.h) so that `debrisbox render` can draw it
// again with other options.
//
// As an observer its state is the number of frames so far and the point snapshots.bin has reached. At a
// checkpoint it waits for the worker to catch up, so that the frames and snapshots.bin hold every frame
// up to the checkpoint. A resumed run numbers its frames on from there, continues snapshots.bin from the
// recorded point (taking the earlier frames from the checkpoint's own run folder when that is another one)
// and, at its end, encodes the whole video again from the PNG frames.
//
// A failure of frames or video (no ffmpeg, say) is a warning: the run and its results go on without them.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "io/states/frame_snapshot.h"
#include "io/states/snapshot_archive.h"
#include "observers/observer.h"
#include "render/frame_worker.h"
#include "render/radius_classes.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

// The radius classes of a scene's outputs (frames, vtk): its frames' bounds (the paper's drag classes without
// frames), and the generator's boulders, and only they, as the last class (`boulder_radius`, 0: none).
RadiusClasses scene_radius_classes(const Scene& scene, double boulder_radius);

FrameSnapshot make_frame_snapshot(const Simulation& sim, const RadiusClasses& classes);

RenderStyle frame_style(const FrameSettings& f, const RadiusClasses& classes);
FrameWorker::ViewChooser frame_view(const FrameSettings& f, Vec2d front_direction);

class FrameOutput : public Observer {
 public:
  // `boulder_radius`: the generator's boulders get their own colour class (0: none). `provenance` heads
  // snapshots.bin. `resumed_from`: the folder of the run whose checkpoint this run continues (empty: a
  // fresh run).
  FrameOutput(const Scene& scene, std::filesystem::path out_dir, Vec2d front_direction, double boulder_radius,
              std::string provenance, std::filesystem::path resumed_from = {});
  ~FrameOutput() override;

  std::string name() const override { return "frames"; }
  bool every_step() const override { return true; }
  void on_start(const Simulation& sim) override;
  void on_step(const Simulation& sim) override;
  void write_files(const Simulation& sim, Stage stage) override;
  void summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json& process) const override;
  void save(BinaryWriter& out) const override;
  void restore(BinaryReader& in) override;

  std::filesystem::path video() const { return video_; }

 private:
  void capture(const Simulation& sim);
  void catch_up();
  void finish();
  void fail(const std::string& why);
  std::vector<std::filesystem::path> archive_sources() const;
  void copy_earlier_frames() const;

  std::filesystem::path out_dir_, video_, resumed_from_;
  std::string provenance_;
  FrameSettings settings_;
  Vec2d front_direction_;
  std::int64_t every_ = 1;
  RadiusClasses classes_;
  std::unique_ptr<SnapshotArchiveWriter> archive_;  // written by the worker thread between catch_up()s
  std::unique_ptr<FrameWorker> worker_;             // started at the first frame this process draws
  // State (saved in checkpoints).
  std::int64_t frames_ = 0;         // frames of the whole run so far (the next PNG's number)
  SnapshotArchivePoint archived_;   // snapshots.bin at the last catch_up()
  std::string error_;               // why frames stopped (empty: they did not)
  // This process only.
  std::int64_t first_frame_ = 0;    // the first frame this process draws (> 0: resumed)
  FrameWorker::Stats stats_;
  double drain_seconds_ = 0.0;
};

}  // namespace debrisbox
