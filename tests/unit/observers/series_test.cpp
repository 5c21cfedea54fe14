// series.csv (src/observers/series.h): one row's bulk numbers from a hand-made state (mobile disks only, the
// front along the given direction, fixed disks alive but still), gravity's work in a free fall, the text of the
// file, the summary's final numbers, and the rows a checkpoint carries.
#include "observers/series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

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

Scene four_disks() {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1, "velocity": [3, 4], "angular_velocity": 2},
                           {"position": [5, 1], "radius": 0.1},
                           {"position": [10, 1], "radius": 0.1, "fixed": true},
                           {"position": [20, 1], "radius": 0.1, "velocity": [9, 0]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})",
                         "series.json");
}

// Disk 3 has left the domain.
std::unique_ptr<Simulation> four_disks_one_removed(const Scene& scene) {
  auto sim = make_simulation(scene, initial_state(scene));
  sim->remove_outside({-1, -1}, {15, 5});
  return sim;
}

TEST(Series, ARowMeasuresTheMobileDisksStillInTheDomain) {
  const Scene scene = four_disks();
  const auto sim = four_disks_one_removed(scene);
  const SeriesRow r = measure_series_row(*sim, {1, 0});
  const double m = 2500 * M_PI * 0.01;
  EXPECT_NEAR(r.kinetic_energy, 0.5 * m * 25 + 0.5 * (0.5 * m * 0.01) * 4, 1e-12) << "translation and spin of disk 0";
  EXPECT_EQ(r.mean_speed, 2.5) << "(5 + 0) / 2: the fixed and the removed disk left out";
  EXPECT_EQ(r.max_speed, 5.0);
  EXPECT_EQ(r.front, 5.0) << "the furthest mobile disk along x";
  EXPECT_EQ(r.alive, 3) << "the fixed disk is in the domain";
  EXPECT_EQ(r.contacts, 0);
  EXPECT_EQ(measure_series_row(*sim, {0, 1}).front, 1.0) << "along another direction";
}

TEST(Series, TheLedgerHasGravitysWorkOfAFreeFall) {
  const Scene scene = load_scene_text(R"({"particles": {"list": [{"position": [0, 10], "radius": 0.1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-3, "end": 1}})",
                                      "fall.json");
  const auto sim = make_simulation(scene, initial_state(scene));
  sim->begin_ledger();
  for (int k = 0; k < 300; ++k) sim->step();
  const SeriesRow r = measure_series_row(*sim, {1, 0});
  const double m = 2500 * M_PI * 0.01;
  // Gravity's work with the mid-step velocity (sim/energy_ledger.h): m g (y0 - y) - dt/2 m g (v0 - v).
  const double drop = 10.0 - sim->state().y[0], v = sim->state().vy[0];
  const double work = m * 9.81 * drop - 0.5e-3 * m * 9.81 * (0.0 - v);
  EXPECT_NEAR(r.ledger.gravity_work, work, 1e-12 * work);
  EXPECT_NEAR(r.kinetic_energy, 0.5 * m * v * v, 1e-12 * work);
  EXPECT_NEAR(r.energy_residual(), 0.0, 1e-9) << "the free fall's energy is all gravity's work";
}

TEST(Series, TheFileIsTheProvenanceTheHeaderAndTheRowsAsWritten) {
  const Scene scene = four_disks();
  const auto sim = four_disks_one_removed(scene);
  TempDir dir("series");
  Series series(dir / "series.csv", "debrisbox test", {1, 0});
  EXPECT_TRUE(series.empty());
  series.on_row(*sim);
  series.write_files(*sim, Observer::Stage::end);
  const std::string text = read_text(dir / "series.csv");
  EXPECT_EQ(text, series.csv());
  const auto rows = csv_rows(text);
  EXPECT_EQ(rows.comments, (std::vector<std::string>{"debrisbox test"}));
  EXPECT_EQ(rows.header, Series::header());
  ASSERT_EQ(rows.rows.size(), 1u);
  EXPECT_EQ(rows.rows[0].size(), 18u);
  EXPECT_EQ(rows.rows[0][2], 2.5);
  EXPECT_EQ(rows.rows[0][4], 5.0);
  EXPECT_EQ(rows.rows[0][7], 3.0);
  EXPECT_EQ(text.substr(text.rfind('\n', text.size() - 2) + 1, 9), "0.000000,") << "the time with 6 decimals";
}

TEST(Series, WithoutAFileRowsAreKeptButNothingIsWritten) {
  const Scene scene = four_disks();
  const auto sim = four_disks_one_removed(scene);
  Series series({}, "p", {1, 0});
  series.on_row(*sim);
  EXPECT_NO_THROW(series.write_files(*sim, Observer::Stage::end));
  EXPECT_FALSE(series.empty());
  EXPECT_EQ(series.last().mean_speed, 2.5);
}

TEST(Series, TheSummaryHasTheEnergyAndTheLastRowsNumbers) {
  const Scene scene = four_disks();
  const auto sim = four_disks_one_removed(scene);
  Series series({}, "p", {1, 0});
  nlohmann::json before, process;
  series.summarise(*sim, before, process);
  EXPECT_TRUE(before.contains("energy"));
  EXPECT_FALSE(before.contains("final")) << "no row yet";
  series.on_row(*sim);
  nlohmann::json after;
  series.summarise(*sim, after, process);
  EXPECT_EQ(after["final"]["mean_speed"], 2.5);
  EXPECT_EQ(after["final"]["front"], 5.0);
  EXPECT_EQ(after["final"]["contacts"], 0);
}

TEST(Series, ARestoredSeriesHasTheSameRowsAndLastRow) {
  const Scene scene = four_disks();
  const auto sim = four_disks_one_removed(scene);
  Series series({}, "p", {1, 0});
  series.on_row(*sim);
  series.on_row(*sim);
  BinaryWriter w;
  series.save(w);
  Series back({}, "p", {1, 0});
  BinaryReader in(w.bytes(), "checkpoint");
  back.restore(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(back.csv(), series.csv());
  EXPECT_EQ(back.last().kinetic_energy, series.last().kinetic_energy);
  EXPECT_EQ(back.last().alive, 3);
  BinaryWriter corrupt;
  corrupt.u64(1u << 30);
  BinaryReader bad(corrupt.bytes(), "checkpoint");
  EXPECT_THROW(back.restore(bad), std::runtime_error);
}

}  // namespace
}  // namespace debrisbox
