// Wall probes (src/observers/wall_probe.h) on a vertical wall of two 1 m elements, base (0, 0), tip (0, 2), with
// known loads: a disk pressed against it by gravity along -x at its equilibrium overlap (force m g, moment
// m g 0.5 about the base, on the lower element only); a disk thrown at it without gravity, whose interval mean
// is its momentum change over the interval's time; run-up from hand-made states; and the state a checkpoint
// carries, which continues the files byte for byte.
#include "observers/wall_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "unit/support/csv_rows.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::csv_rows;
using test_support::read_text;
using test_support::TempDir;

constexpr double kRadius = 0.1, kKn = 1e6, kDt = 1e-4;
const double kMass = 2500 * M_PI * kRadius * kRadius;  // 78.5 kg/m
const double kWeight = kMass * 9.81;                     // N/m

Scene gate_scene(const std::string& gravity) {
  return load_scene_text(R"({"gravity": )" + gravity + R"(,
    "particles": {"list": [{"position": [0.5, 0.5], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "gate", "points": [[0, 0], [0, 2]], "element_length": 1, "record_forces": true}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 200, "eta_s": 100},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 200, "eta_s": 100}},
    "time": {"dt": 1e-4, "end": 1}})",
                         "gate.json");
}

// The disk at rest against the gate at x = r - m g / Kn: the spring carries its weight from the first step.
std::unique_ptr<Simulation> resting(const Scene& scene) {
  ParticleState s = initial_state(scene);
  s.x[0] = kRadius - kWeight / kKn;
  return make_simulation(scene, s);
}

// `rows` output rows of `every` steps each.
void run(Simulation& sim, WallProbe& probe, int rows, int every) {
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < every; ++k) {
      sim.step();
      probe.on_step(sim);
    }
    probe.on_row(sim);
  }
}

TEST(WallProbe, TheNormalFacesThePushAndTheBaseIsTheFirstPoint) {
  const Scene scene = gate_scene("[-9.81, 0]");
  const auto sim = resting(scene);
  TempDir dir("wall_probe");
  const WallProbe against(scene, *sim, 0, {-1, 0}, dir.path(), "p");
  EXPECT_EQ(against.normal().x, -1.0);
  EXPECT_EQ(against.normal().y, 0.0);
  EXPECT_EQ(against.base().y, 0.0);
  EXPECT_EQ(against.name(), "wall:gate");
  EXPECT_EQ(WallProbe(scene, *sim, 0, {1, 0.2}, dir.path(), "p").normal().x, 1.0) << "turned to face the push";
}

TEST(WallProbe, ADiskRestingOnTheGateLoadsItWithItsWeightAtHalfTheElementsHeight) {
  const Scene scene = gate_scene("[-9.81, 0]");
  const auto sim = resting(scene);
  TempDir dir("wall_probe");
  WallProbe probe(scene, *sim, 0, {-1, 0}, dir.path(), "test run");
  run(*sim, probe, 2, 100);
  probe.write_files(*sim, Observer::Stage::end);

  const auto totals = csv_rows(read_text(dir / "wall_gate.csv"));
  EXPECT_EQ(totals.comments.front(), "test run, wall gate");
  EXPECT_EQ(totals.header, "time_s,normal_force_mean_N_per_m,normal_force_peak_N_per_m,moment_mean_Nm_per_m,moment_peak_Nm_per_m");
  ASSERT_EQ(totals.rows.size(), 2u);
  for (const auto& r : totals.rows) {
    EXPECT_NEAR(r[1], kWeight, 1e-7 * kWeight);
    EXPECT_NEAR(r[2], kWeight, 1e-7 * kWeight);
    EXPECT_NEAR(r[3], 0.5 * kWeight, 1e-7 * kWeight) << "the weight times the contact's height 0.5 m";
    EXPECT_NEAR(r[4], 0.5 * kWeight, 1e-7 * kWeight);
  }
  EXPECT_NEAR(totals.rows[1][0], 0.02, 1e-9);

  const auto elements = csv_rows(read_text(dir / "wall_gate_elements.csv"));
  ASSERT_EQ(elements.rows.size(), 4u) << "two elements per row";
  EXPECT_EQ(elements.rows[0][1], 0.0);
  EXPECT_EQ(elements.rows[0][3], 0.5) << "the lower element's middle";
  EXPECT_NEAR(elements.rows[0][4], -kWeight, 1e-7 * kWeight) << "pushed towards -x";
  EXPECT_NEAR(elements.rows[0][6], kWeight, 1e-7 * kWeight);
  EXPECT_EQ(elements.rows[1][3], 1.5);
  EXPECT_EQ(elements.rows[1][6], 0.0) << "the upper element is not touched";

  const WallProbeSummary s = probe.summary();
  EXPECT_EQ(s.wall, "gate");
  EXPECT_DOUBLE_EQ(s.impact_time, kDt) << "the first step";
  EXPECT_NEAR(s.peak_normal_force, kWeight, 1e-7 * kWeight);
  EXPECT_NEAR(s.mean_normal_force_after_impact, kWeight, 1e-7 * kWeight);
  EXPECT_NEAR(s.peak_moment, 0.5 * kWeight, 1e-7 * kWeight);
  EXPECT_NEAR(s.max_runup, 0.6, 1e-12) << "the disk's top, 0.5 + r, along the gate";
}

TEST(WallProbe, AnIntervalsMeanIsTheImpulseOverItsTimeAndItsPeakTheLargestStep) {
  const Scene scene = gate_scene("[0, 0]");
  ParticleState s = initial_state(scene);
  s.x[0] = 0.3;
  s.vx[0] = -1.0;
  const auto sim = make_simulation(scene, s);
  TempDir dir("wall_probe");
  WallProbe probe(scene, *sim, 0, {-1, 0}, dir.path(), "p");
  run(*sim, probe, 1, 2500);  // contact at 0.2 s, for about pi sqrt(m / Kn) = 0.028 s
  probe.write_files(*sim, Observer::Stage::end);
  ASSERT_GT(sim->state().vx[0], 0.0) << "it bounced back";
  const double impulse = kMass * (sim->state().vx[0] - (-1.0));  // N s/m: the only force on it was the gate's
  const auto totals = csv_rows(read_text(dir / "wall_gate.csv"));
  ASSERT_EQ(totals.rows.size(), 1u);
  EXPECT_NEAR(totals.rows[0][1], impulse / (2500 * kDt), 1e-6 * impulse / (2500 * kDt));
  EXPECT_GT(totals.rows[0][2], 5.0 * totals.rows[0][1]) << "the pulse is far above the interval's mean";
  const WallProbeSummary sum = probe.summary();
  EXPECT_NEAR(sum.impact_time, 0.2, 2e-3);
  EXPECT_GT(sum.peak_time, sum.impact_time);
  EXPECT_LT(sum.peak_time, sum.impact_time + 0.03);
  EXPECT_NEAR(sum.peak_normal_force, totals.rows[0][2], 1e-8 * sum.peak_normal_force) << "the CSV has 9 digits";
}

TEST(WallProbe, ADiskThatRanUpTheGateAndFellBackDownIsSeen) {
  const Scene scene = gate_scene("[-9.81, 0]");
  const auto sim = resting(scene);
  TempDir dir("wall_probe");
  WallProbe probe(scene, *sim, 0, {-1, 0}, dir.path(), "p");
  ParticleState s;
  s.resize(3);
  s.x = {0.5, 4.0, -0.5};  // in the 3 m band in front of the gate; beyond it; behind the gate
  s.y = {1.0, 1.9, 1.9};
  s.radius = {0.1, 0.1, 0.1};
  s.vy = {2.0, 9.0, 9.0};
  probe.observe_runup(s, 1.0);
  s.y[0] = 0.4;
  s.vy[0] = -1.0;
  probe.observe_runup(s, 2.0);
  const WallProbeSummary sum = probe.summary();
  EXPECT_DOUBLE_EQ(sum.max_runup, 1.1);
  EXPECT_EQ(sum.max_runup_time, 1.0);
  EXPECT_EQ(sum.max_rising_speed, 2.0);
  EXPECT_EQ(sum.max_falling_speed, 1.0);
  EXPECT_TRUE(sum.ran_up_and_fell_back) << "above a third of the 2 m gate, then down it at more than 0.5 m/s";
  probe.write_files(*sim, Observer::Stage::end);
  const auto runup = csv_rows(read_text(dir / "wall_gate_runup.csv"));
  ASSERT_EQ(runup.rows.size(), 2u);
  EXPECT_EQ(runup.rows[0], (std::vector<double>{1.0, 1.0, 1.1, 2.0}));
  EXPECT_EQ(runup.rows[1], (std::vector<double>{2.0, 1.0, 0.5, -1.0}));
}

TEST(WallProbe, TheSummaryNamesTheWallAndAnUntouchedWallHasNoImpact) {
  const Scene scene = gate_scene("[0, 0]");
  const auto sim = make_simulation(scene, initial_state(scene));  // at x = 0.5, at rest: never touches
  TempDir dir("wall_probe");
  WallProbe probe(scene, *sim, 0, {-1, 0}, dir.path(), "p");
  run(*sim, probe, 1, 10);
  nlohmann::json summary, process;
  probe.summarise(*sim, summary, process);
  EXPECT_EQ(summary["walls"]["gate"]["impact_time"], -1.0);
  EXPECT_EQ(summary["walls"]["gate"]["peak_normal_force_N_per_m"], 0.0);
  EXPECT_EQ(summary["walls"]["gate"]["ran_up_and_fell_back"], false);
  EXPECT_FALSE(summary.contains("analysis")) << "no design estimate without the analysis block";
  EXPECT_TRUE(process.is_null());
}

TEST(WallProbe, ARestoredProbeContinuesTheFilesByteForByte) {
  const Scene scene = gate_scene("[0, 0]");
  ParticleState s = initial_state(scene);
  s.x[0] = 0.21;  // touching from 0.11 s (step 1100) on
  s.vx[0] = -1.0;
  TempDir a("wall_probe_a"), b("wall_probe_b");
  const auto whole = make_simulation(scene, s);
  WallProbe straight(scene, *whole, 0, {-1, 0}, a.path(), "p");
  run(*whole, straight, 3, 500);
  BinaryWriter state;
  {
    const auto first = make_simulation(scene, s);
    WallProbe before(scene, *first, 0, {-1, 0}, b.path(), "p");
    run(*first, before, 2, 500);
    for (int k = 0; k < 120; ++k) {  // part of an interval, in contact, carried in the checkpoint
      first->step();
      before.on_step(*first);
    }
    before.save(state);
  }
  const auto second = make_simulation(scene, s);
  for (int k = 0; k < 1120; ++k) second->step();
  WallProbe after(scene, *second, 0, {-1, 0}, b.path(), "p");
  BinaryReader in(state.bytes(), "checkpoint");
  after.restore(in);
  EXPECT_TRUE(in.at_end());
  for (int k = 0; k < 380; ++k) {
    second->step();
    after.on_step(*second);
  }
  after.on_row(*second);
  straight.write_files(*whole, Observer::Stage::end);
  after.write_files(*second, Observer::Stage::end);
  for (const char* f : {"wall_gate.csv", "wall_gate_elements.csv", "wall_gate_runup.csv"}) {
    EXPECT_EQ(read_text(a / f), read_text(b / f)) << f;
  }
  EXPECT_EQ(straight.summary().peak_normal_force, after.summary().peak_normal_force);
  EXPECT_GT(after.summary().peak_normal_force, 0.0);
}

TEST(WallProbe, AStateOfAnotherWallIsRefused) {
  const Scene scene = gate_scene("[0, 0]");
  const auto sim = make_simulation(scene, initial_state(scene));
  TempDir dir("wall_probe");
  WallProbe probe(scene, *sim, 0, {-1, 0}, dir.path(), "p");
  BinaryWriter other;
  other.vec(std::vector<double>{0, 0, 0});
  other.vec(std::vector<double>{0, 0, 0});
  BinaryReader in(other.bytes(), "checkpoint");
  try {
    probe.restore(in);
    ADD_FAILURE() << "restored";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "wall gate: 3 elements in the checkpoint, 2 in the scene");
  }
}

}  // namespace
}  // namespace debrisbox
