// Frames of a run (src/app/run/frame_output.h): the radius classes of a scene, a frame's snapshot of the simulation,
// the style and the views (the front close-up at the 97th percentile along the flow), and the observer in a small
// run without video: a frame every 1/fps, the PNGs, snapshots.bin, the summary, and the refusal of a checkpoint
// whose snapshots.bin point does not fit.
#include "app/run/frame_output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "model/scene_particles.h"
#include "render/png_writer.h"
#include "render/view.h"
#include "scene/load_scene.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

Scene scene(const std::string& frames) {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 0.5], "radius": 0.1, "velocity": [1, 0]},
                           {"position": [1, 0.3], "radius": 0.3}, {"position": [2, 0.3], "radius": 0.2}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-3, 0], [3, 0]], "element_length": 3, "record_forces": true}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})" + frames + "}",
                         "frames.json");
}

const std::string kSmallFrames =
    R"(, "output": {"frames": {"fps": 100, "width": 64, "height": 48, "video": false, "radius_classes": [0.15, 0.25],
                               "colour": "speed", "velocity_vectors": true}})";

TEST(FrameOutput, TheRadiusClassesAreTheFramesBoundsAndTheBouldersLast) {
  const RadiusClasses framed = scene_radius_classes(scene(kSmallFrames), 1.0);
  EXPECT_EQ(framed.upper, (std::vector<double>{0.15, 0.25}));
  EXPECT_EQ(framed.boulder_radius, 1.0);
  EXPECT_EQ(framed.classify(0.1), 0);
  EXPECT_EQ(framed.classify(0.2), 1);
  EXPECT_EQ(framed.classify(0.3), 2);
  EXPECT_EQ(framed.classify(1.0), 3);
  const RadiusClasses plain = scene_radius_classes(scene(""), 0.0);
  EXPECT_EQ(plain.upper, (std::vector<double>{0.5, 0.75})) << "the paper's drag classes without frames";
  EXPECT_EQ(plain.boulder_radius, 0.0);
}

TEST(FrameOutput, ASnapshotHoldsTheDisksInTheDomainAndTheWallLoads) {
  const Scene s = scene(kSmallFrames);
  ParticleState state = initial_state(s);
  state.y[1] = 0.299;  // 1 mm into the floor
  const auto sim = make_simulation(s, state);
  sim->step();
  sim->remove_outside({-3, -3}, {1.5, 3});  // the third disk leaves
  const FrameSnapshot f = make_frame_snapshot(*sim, scene_radius_classes(s, 0.0));
  EXPECT_EQ(f.time, 1e-4);
  ASSERT_EQ(f.disks.size(), 2u);
  EXPECT_EQ(f.disks[0].x, sim->state().x[0]);
  EXPECT_EQ(f.disks[0].vx, sim->state().vx[0]);
  EXPECT_EQ(f.disks[0].radius_class, 0);
  EXPECT_EQ(f.disks[1].radius_class, 2);
  ASSERT_EQ(f.segments.size(), 2u) << "6 m in 3 m elements";
  EXPECT_EQ(f.segments[0].ax, -3.0);
  EXPECT_EQ(f.segments[1].bx, 3.0);
  EXPECT_EQ(f.segments[1].fy, sim->segment_force_y()[1]);
  EXPECT_LT(f.segments[1].fy, 0.0) << "the disk pressing on the second element";
}

TEST(FrameOutput, TheStyleFollowsTheFrameSettings) {
  const Scene s = scene(kSmallFrames);
  const RadiusClasses classes = scene_radius_classes(s, 0.0);
  const RenderStyle st = frame_style(*s.output.frames, classes);
  EXPECT_EQ(st.colour, RenderStyle::Colour::speed);
  EXPECT_TRUE(st.velocity_vectors);
  EXPECT_FALSE(st.force_vectors);
  EXPECT_EQ(st.class_labels, classes.labels());
}

TEST(FrameOutput, TheFrontViewCentresAQuarterBehindThe97thPercentile) {
  FrameSettings f;
  f.view = FrameSettings::View::front;
  f.front_width = 40;
  f.width = 80;
  f.height = 60;
  FrameSnapshot snap;
  for (int k = 0; k < 100; ++k) snap.disks.push_back({static_cast<double>(k), 2.0, 0.1, 0, 0, 0});
  snap.disks.push_back({500.0, 7.0, 0.1, 0, 0, 0});  // a grain flung far ahead does not drag the view
  const View v = frame_view(f, {1, 0})(snap);
  // 101 disks: the 97th percentile is the 97th along (x = 97); the view's centre 10 m behind it.
  EXPECT_EQ(v.cx, 87.0);
  EXPECT_EQ(v.cy, 2.0) << "the middle height of the disks in the last three quarters of the width";
  EXPECT_EQ(v.width_m, 40.0);
  EXPECT_EQ(v.width_px, 80);
  const View empty = frame_view(f, {1, 0})(FrameSnapshot{});
  EXPECT_EQ(empty.cx, 0.0);
}

TEST(FrameOutput, TheWindowAndDomainViewsFitTheirBoxes) {
  FrameSettings f;
  f.view = FrameSettings::View::window;
  f.window_min = {0, 0};
  f.window_max = {10, 5};
  f.rotation = 90;
  FrameSnapshot snap;
  snap.disks.push_back({100.0, 100.0, 1.0, 0, 0, 0});
  const View w = frame_view(f, {1, 0})(snap);
  const View fitted = fit_view(0, 0, 10, 5, f.width, f.height, 0.0, M_PI / 2);
  EXPECT_EQ(w.cx, fitted.cx);
  EXPECT_EQ(w.width_m, fitted.width_m);
  EXPECT_DOUBLE_EQ(w.rotation, M_PI / 2) << "degrees in the scene, radians in the view";
  f.view = FrameSettings::View::domain;
  const View d = frame_view(f, {1, 0})(snap);
  EXPECT_EQ(d.cx, whole_domain_view(snap, f.width, f.height, 0.05, M_PI / 2).cx);
}

TEST(FrameOutput, ARunDrawsAFrameEveryOneOverFpsIntoPngsAndSnapshots) {
  const Scene s = scene(kSmallFrames);
  const auto sim = make_simulation(s, initial_state(s));
  TempDir dir("frame_output");
  FrameOutput frames(s, dir.path(), {1, 0}, 0.0, "test provenance");
  EXPECT_TRUE(frames.video().empty()) << "video false";
  frames.on_start(*sim);
  for (int k = 0; k < 300; ++k) {
    sim->step();
    frames.on_step(*sim);  // every 100 steps: 1 / (100 fps x 1e-4 s)
  }
  frames.write_files(*sim, Observer::Stage::end);
  for (int k = 0; k < 4; ++k) {
    const RgbImage png = read_png(FrameWorker::frame_file(dir.path(), k));
    EXPECT_EQ(png.width, 64);
    EXPECT_EQ(png.height, 48);
  }
  EXPECT_FALSE(fs::exists(FrameWorker::frame_file(dir.path(), 4)));
  SnapshotArchiveReader archive(dir / "snapshots.bin");
  EXPECT_EQ(archive.provenance(), "test provenance");
  for (int k = 0; k < 4; ++k) {
    const std::optional<FrameSnapshot> f = archive.next();
    ASSERT_TRUE(f) << k;
    EXPECT_NEAR(f->time, 0.01 * k, 1e-12);
    EXPECT_EQ(f->disks.size(), 3u);
  }
  EXPECT_FALSE(archive.next());
  nlohmann::json summary, process;
  frames.summarise(*sim, summary, process);
  EXPECT_EQ(summary["frames"]["frames"], 4);
  EXPECT_EQ(summary["frames"]["video"], "");
  EXPECT_EQ(process["frames"]["frames_drawn"], 4);
}

TEST(FrameOutput, ACheckpointWhoseSnapshotsPointDoesNotFitIsRefused) {
  const Scene s = scene(kSmallFrames);
  TempDir dir("frame_output");
  FrameOutput frames(s, dir.path(), {1, 0}, 0.0, "p");
  BinaryWriter w;
  for (std::uint64_t v : {5u, 4u, 0u, 0u, 0u}) w.u64(v);  // 5 frames drawn, 4 archived
  w.str("");
  BinaryReader in(w.bytes(), "checkpoint");
  try {
    frames.restore(in);
    ADD_FAILURE() << "restored";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "frames: the checkpoint's snapshots.bin point is inconsistent");
  }
}

TEST(FrameOutput, FramesThatHadFailedStayOffAfterARestore) {
  const Scene s = scene(kSmallFrames);
  const auto sim = make_simulation(s, initial_state(s));
  TempDir dir("frame_output");
  FrameOutput frames(s, dir.path(), {1, 0}, 0.0, "p");
  BinaryWriter w;
  for (std::uint64_t v : {3u, 2u, 0u, 0u, 0u}) w.u64(v);
  w.str("no ffmpeg");
  BinaryReader in(w.bytes(), "checkpoint");
  frames.restore(in);
  frames.on_step(*sim);
  frames.write_files(*sim, Observer::Stage::end);
  nlohmann::json summary, process;
  frames.summarise(*sim, summary, process);
  EXPECT_EQ(summary["frames"], nlohmann::json::parse(R"({"error": "no ffmpeg"})"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
}

}  // namespace
}  // namespace debrisbox
