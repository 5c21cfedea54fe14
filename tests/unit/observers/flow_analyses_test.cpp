// The paper's analyses as one observer (src/observers/flow_analyses.h), fed hand-made states at known output
// times: five mobile disks on a flat bed (one flung 5 m up) and a fixed one, moving, then at rest with one disk
// moved to the front. The rows of mean_velocity.csv and flow_metrics.csv, the profile and the field due at their
// times, the deposit once the flow has stopped, the segregation files at the end, the summary, and the state a
// checkpoint carries, which continues every file byte for byte.
#include "observers/flow_analyses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/deposit.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "unit/support/csv_rows.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::csv_rows;
using test_support::read_text;
using test_support::TempDir;

// Speeds 2, 2, 5, 1, 2 (mean 2.4); along the flow 2, 2, 3, 1, 2 (mean 2). Disk 4 flies 4.85 m above the bed.
Scene flow_scene(const std::string& analysis_extra = "") {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 0.15], "radius": 0.15, "velocity": [2, 0]},
                           {"position": [1, 0.25], "radius": 0.25, "velocity": [2, 0]},
                           {"position": [2, 0.15], "radius": 0.15, "velocity": [3, 4]},
                           {"position": [3, 0.25], "radius": 0.25, "velocity": [1, 0]},
                           {"position": [10, 5], "radius": 0.15, "velocity": [2, 0]},
                           {"position": [-5, 0.2], "radius": 0.2, "fixed": true}]},
    "geometry": {"walls": [{"name": "bed", "points": [[-20, 0], [40, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "analysis": {"bed": "bed", "profiles": {"times": [1.0], "layers": 2, "min_layer_count": 1},
                 "fields": {"times": [0.5]}, "head_count": 3, "radius_class_width": 0.1)" +
                             analysis_extra + R"(},
    "time": {"dt": 1e-3, "end": 3, "output_interval": 0.5}})",
                         "flow.json");
}

// The flow come to rest, disk 0 moved from the back to the front (x = 12).
ParticleState at_rest(ParticleState s) {
  for (std::size_t i = 0; i < s.size(); ++i) s.vx[i] = s.vy[i] = 0.0;
  s.x[0] = 12.0;
  return s;
}

// A simulation holding `s` at time `t` of a run that started at 0 (t / dt steps in).
std::unique_ptr<Simulation> at(const Scene& scene, const ParticleState& s, double t) {
  return make_simulation(scene, s, 0.0, std::llround(t / scene.time.dt));
}

void row(FlowAnalyses& a, const Scene& scene, const ParticleState& s, double t) { a.on_row(*at(scene, s, t)); }

// Disk 1 is the one with two neighbours within 3 (r + r_median) = 1.2 m: disks 0 and 2, whose mean velocity
// (2.5, 2) it deviates from by (0.5, 2), at a speed of 2 m/s.
const double kRoughness = std::sqrt(0.5 * 0.5 + 2.0 * 2.0) / 2.0;

TEST(FlowAnalyses, EachRowHasTheMeanSpeedTheFlowVelocityAndTheScattering) {
  const Scene scene = flow_scene();
  const ParticleState moving = initial_state(scene);
  TempDir dir("flow_analyses");
  FlowAnalyses a(scene, moving, dir.path(), "test run");
  EXPECT_EQ(a.name(), "analyses");
  row(a, scene, moving, 0.0);
  row(a, scene, at_rest(moving), 0.5);
  const auto sim = at(scene, at_rest(moving), 0.5);
  a.write_files(*sim, Observer::Stage::checkpoint);
  const auto mean = csv_rows(read_text(dir / "mean_velocity.csv"));
  EXPECT_EQ(mean.comments.front(), "test run");
  EXPECT_EQ(mean.header, "time_s,mean_speed_m_per_s,mean_flow_velocity_m_per_s");
  ASSERT_EQ(mean.rows.size(), 2u);
  EXPECT_EQ(mean.rows[0], (std::vector<double>{0.0, 2.4, 2.0})) << "the fixed disk left out";
  EXPECT_EQ(mean.rows[1], (std::vector<double>{0.5, 0.0, 0.0}));
  const auto metrics = csv_rows(read_text(dir / "flow_metrics.csv"));
  ASSERT_EQ(metrics.rows.size(), 2u);
  EXPECT_EQ(metrics.rows[0][1], 1.0) << "one isolated disk";
  EXPECT_EQ(metrics.rows[0][2], 0.2) << "of five mobile ones";
  EXPECT_EQ(metrics.rows[0][3], 4.85) << "its lowest point above the bed";
  EXPECT_NEAR(metrics.rows[0][4], kRoughness, 1e-5) << "6 digits";
  EXPECT_FALSE(fs::exists(dir / "passes_by_radius.csv")) << "the segregation files only at the end";
  EXPECT_TRUE(fs::exists(dir / "head_overturn.csv"));
}

TEST(FlowAnalyses, TheProfileAndTheFieldAreTakenAtTheirTimes) {
  const Scene scene = flow_scene();
  const ParticleState moving = initial_state(scene);
  TempDir dir("flow_analyses");
  FlowAnalyses a(scene, moving, dir.path(), "p");
  for (double t : {0.0, 0.5, 1.0}) row(a, scene, moving, t);
  a.write_files(*at(scene, moving, 1.0), Observer::Stage::checkpoint);
  const std::string field = read_text(dir / "fields" / "t0.5.csv");
  EXPECT_CONTAINS(field, "# p\nid,x_m,y_m,vx_m_per_s,vy_m_per_s,radius_m\n0,0.000000,0.150000,2.000000,0.000000,0.1500\n");
  EXPECT_CONTAINS(field, "\n5,-5.000000,0.200000,0.000000,0.000000,0.2000\n") << "every disk still in the domain";
  EXPECT_FALSE(fs::exists(dir / "fields" / "t0.csv"));
  const auto fits = csv_rows(read_text(dir / "profile_fits.csv"));
  ASSERT_EQ(fits.rows.size(), 1u);
  const auto& f = fits.rows[0];
  EXPECT_EQ(f[0], 1.0);
  EXPECT_EQ(f[1], 3.2) << "the section at the flow's centroid, (0 + 1 + 2 + 3 + 10) / 5";
  EXPECT_EQ(f[2], 0.5) << "the depth: the highest top in the section (the flyer at 10 m is outside it)";
  EXPECT_EQ(f[3], 4.0);
  EXPECT_TRUE(std::isnan(f[4])) << "two layers are too few for Takahashi's fit: an empty cell";
  EXPECT_EQ(f[5], 2.0) << "the section's mean u, (2 + 2 + 3 + 1) / 4";
  EXPECT_EQ(csv_rows(read_text(dir / "velocity_profiles.csv")).rows.size(), 2u) << "a row per layer";
  nlohmann::json summary, process;
  a.summarise(*at(scene, moving, 1.0), summary, process);
  ASSERT_EQ(summary["analysis"]["profiles"].size(), 1u);
  EXPECT_EQ(summary["analysis"]["profiles"][0]["depth_m"], 0.5);
  EXPECT_TRUE(summary["analysis"]["profiles"][0]["surface_velocity_m_per_s"].is_null());
}

TEST(FlowAnalyses, TheDepositIsMeasuredOnceTheFlowHasStopped) {
  const Scene scene = flow_scene();
  const ParticleState moving = initial_state(scene), rest = at_rest(moving);
  TempDir dir("flow_analyses");
  FlowAnalyses a(scene, moving, dir.path(), "p");
  row(a, scene, rest, 0.0);  // at rest, but within the first 0.5 s: not a deposit yet
  row(a, scene, moving, 0.5);
  row(a, scene, rest, 1.5);
  row(a, scene, rest, 2.0);
  nlohmann::json summary, process;
  a.summarise(*at(scene, rest, 2.0), summary, process);
  const nlohmann::json& d = summary["analysis"]["deposit"];
  const Deposit expected = measure_deposit(rest, Bed(bed_polyline(scene)), Vec2d{1, 0});
  EXPECT_EQ(d["time"], 1.5) << "the first row at rest after the first half second";
  EXPECT_EQ(d["settled"], true);
  EXPECT_EQ(d["length_m"], expected.length);
  EXPECT_EQ(d["count"], expected.count);
  EXPECT_EQ(d["paper_length_m"], 86.8);
  EXPECT_EQ(summary["analysis"]["mean_flow_velocity_end_m_per_s"], 0.0);
  EXPECT_EQ(summary["analysis"]["scattering"]["max_isolated"], 1);
  EXPECT_NEAR(summary["analysis"]["scattering"]["max_height_above_bed_m"].get<double>(), 4.85, 1e-12);
  EXPECT_NEAR(summary["analysis"]["velocity_roughness_mean"].get<double>(), kRoughness, 1e-12)
      << "averaged over the one moving row only";
}

TEST(FlowAnalyses, TheSegregationFilesCompareTheEndWithTheRelease) {
  const Scene scene = flow_scene();
  const ParticleState moving = initial_state(scene), rest = at_rest(moving);
  TempDir dir("flow_analyses");
  FlowAnalyses a(scene, moving, dir.path(), "p");
  row(a, scene, rest, 0.5);
  a.write_files(*at(scene, rest, 0.5), Observer::Stage::end);
  // Disk 0 overtook the four others (rank 5 -> 1); each of them fell back by one.
  const auto passes = csv_rows(read_text(dir / "passes_by_radius.csv"));
  EXPECT_EQ(passes.header, "radius_lo_m,radius_hi_m,count,mean_passes");
  ASSERT_EQ(passes.rows.size(), 2u);
  EXPECT_EQ(passes.rows[0], (std::vector<double>{0.1, 0.2, 3.0, 0.666667})) << "(4 - 1 - 1) / 3";
  EXPECT_EQ(passes.rows[1], (std::vector<double>{0.2, 0.3, 2.0, -1.0}));
  const auto ranks = csv_rows(read_text(dir / "head_radii.csv"));
  ASSERT_EQ(ranks.rows.size(), 3u) << "head_count 3";
  EXPECT_EQ(ranks.rows[0], (std::vector<double>{1, 0.15, 0.15}));
  EXPECT_EQ(ranks.rows[1], (std::vector<double>{2, 0.25, 0.15}));
  EXPECT_EQ(ranks.rows[2], (std::vector<double>{3, 0.15, 0.25}));
}

TEST(FlowAnalyses, WithAPlainTheHeadSampleHasItsOwnColumnsAndAnUnsettledDepositIsStillReported) {
  const Scene scene = flow_scene(R"(, "plain_start": 2.5)");
  const ParticleState moving = initial_state(scene);
  TempDir dir("flow_analyses");
  FlowAnalyses a(scene, moving, dir.path(), "p");
  row(a, scene, moving, 1.0);
  const auto sim = at(scene, moving, 1.0);
  a.write_files(*sim, Observer::Stage::checkpoint);
  const auto mean = csv_rows(read_text(dir / "mean_velocity.csv"));
  EXPECT_EQ(mean.header, "time_s,mean_speed_m_per_s,mean_flow_velocity_m_per_s,head_sample_count,"
                         "head_sample_mean_velocity_m_per_s");
  // On the plain: disk 3 (x = 3) and the flyer (x = 10); the head sample is the front two thirds: the flyer.
  EXPECT_EQ(mean.rows.at(0), (std::vector<double>{1.0, 2.4, 2.0, 1.0, 2.0}));
  nlohmann::json summary, process;
  a.summarise(*sim, summary, process);
  EXPECT_EQ(summary["analysis"]["deposit"]["settled"], false);
  EXPECT_EQ(summary["analysis"]["deposit"]["time"], 1.0);
  EXPECT_EQ(summary["analysis"]["mean_flow_velocity_end_m_per_s"], 2.0) << "the head sample's";
}

TEST(FlowAnalyses, ARestoredObserverContinuesEveryFileByteForByte) {
  const Scene scene = flow_scene();
  const ParticleState moving = initial_state(scene), rest = at_rest(moving);
  TempDir a_dir("flow_analyses_a"), b_dir("flow_analyses_b");
  FlowAnalyses whole(scene, moving, a_dir.path(), "p");
  BinaryWriter state;
  {
    FlowAnalyses before(scene, moving, b_dir.path(), "p");
    for (FlowAnalyses* o : {&whole, &before}) {
      row(*o, scene, moving, 0.0);
      row(*o, scene, moving, 0.5);
    }
    before.save(state);
  }
  FlowAnalyses after(scene, ParticleState{}, b_dir.path(), "p");
  BinaryReader in(state.bytes(), "checkpoint");
  after.restore(in);
  EXPECT_TRUE(in.at_end());
  for (FlowAnalyses* o : {&whole, &after}) {
    row(*o, scene, moving, 1.0);
    row(*o, scene, rest, 1.5);
    o->write_files(*at(scene, rest, 1.5), Observer::Stage::end);
  }
  for (const char* f : {"mean_velocity.csv", "flow_metrics.csv", "head_overturn.csv", "velocity_profiles.csv",
                        "profile_fits.csv", "fields/t0.5.csv", "passes_by_radius.csv", "head_radii.csv"}) {
    EXPECT_EQ(read_text(a_dir / f), read_text(b_dir / f)) << f;
  }
}

TEST(FlowAnalyses, AnInconsistentReferenceStateIsRefused) {
  const Scene scene = flow_scene();
  FlowAnalyses a(scene, ParticleState{}, "unused", "p");
  BinaryWriter w;
  w.vec(std::vector<double>{1, 2});
  for (int k = 0; k < 4; ++k) w.vec(std::vector<double>{1});
  w.vec(std::vector<std::uint8_t>{0, 0});
  w.vec(std::vector<std::uint8_t>{1, 1});
  BinaryReader in(w.bytes(), "checkpoint");
  try {
    a.restore(in);
    ADD_FAILURE() << "restored";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "analyses: inconsistent reference state");
  }
}

}  // namespace
}  // namespace debrisbox
