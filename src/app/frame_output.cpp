#include "app/frame_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/radius_classes.h"
#include "render/view.h"

namespace debrisbox {

namespace fs = std::filesystem;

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

FrameOutput::FrameOutput(const Scene& scene, const fs::path& out_dir, Vec2d dir, double boulder_radius,
                         const std::string& provenance)
    : archive_(std::make_unique<SnapshotArchiveWriter>(out_dir / "snapshots.bin", provenance)) {
  // The generator's boulders, and only they, form the last class (log-normal radii are clipped below them).
  classes_.boulder_radius = boulder_radius;
  const FrameSettings& f = *scene.output.frames;
  every_ = std::max<std::int64_t>(1, std::llround(1.0 / (f.fps * scene.time.dt)));
  video_ = f.video ? out_dir / (scene.name + ".mp4") : fs::path();
  FrameWorker::Options options;
  options.queue_capacity = 16;
  options.after_frame = [archive = archive_.get()](const FrameSnapshot& s) { archive->append(s); };
  worker_ = std::make_unique<FrameWorker>(out_dir, video_, f.fps, frame_view(f, dir), frame_style(f, classes_), options);
}

FrameOutput::~FrameOutput() = default;

void FrameOutput::maybe_capture(const Simulation& sim, std::int64_t steps) {
  if (steps % every_ != 0) return;
  worker_->submit(make_frame_snapshot(sim, classes_));
}

FrameWorker::Stats FrameOutput::finish() {
  worker_->finish();
  archive_->commit();
  return worker_->stats();
}

}  // namespace debrisbox
