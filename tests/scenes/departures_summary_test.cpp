// summary.json's particles.departures: every particle removed for leaving the domain is one departure (count =
// removed), the first 100 listed with when, where and how fast, and the energy bound they were judged by. A
// disk that falls out of the domain under gravity is a departure, not a blow-up (exit 0).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;

constexpr double kMass = 2500.0 * M_PI * 0.3 * 0.3;  // r 0.3 m at the default density

// `n` disks (r 0.3 m) in a column 1 m apart at x = 0, disk i moving along +x at 10 + 0.1 i m/s, no gravity:
// they never touch, and leave the domain (x > 5) at 5 / v, the fastest first.
std::string column(int n) {
  std::string list;
  for (int i = 0; i < n; ++i) {
    list += (i ? ", " : "") + std::string(R"({"position": [0, )") + std::to_string(i) + R"(], "radius": 0.3, "velocity": [)" +
            std::to_string(10.0 + 0.1 * i) + ", 0]}";
  }
  return R"({
    "name": "column",
    "gravity": [0, 0],
    "particles": {"list": [)" + list + R"(]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3}},
    "domain": {"min": [-10, -10], "max": [5, 200]},
    "time": {"dt": 2.5e-4, "end": 0.6, "output_interval": 0.05}})";
}

TEST(DepartureSummary, SummaryCountsEveryRemovedParticleAndListsTheFirstHundred) {
  ScratchDir dir("departures");
  const int n = 120;
  spit(dir / "column.json", column(n));
  const auto r = run_cli(dir, "column.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir / "out/column/summary.json"));
  const auto& p = summary.at("particles");
  EXPECT_EQ(p.at("removed"), n);
  EXPECT_EQ(p.at("alive"), 0);
  const auto& d = p.at("departures");
  EXPECT_EQ(d.at("count"), p.at("removed"));
  ASSERT_EQ(d.at("first").size(), 100u);
  // The bound: the kinetic energy at the start (no gravity, no contacts).
  double energy = 0.0;
  for (int i = 0; i < n; ++i) energy += 0.5 * kMass * std::pow(10.0 + 0.1 * i, 2);
  EXPECT_NEAR(d.at("energy_bound_J_per_m").get<double>(), energy, 1e-9 * energy);
  double last_time = 0.0;
  for (const auto& e : d.at("first")) {
    const int i = e.at("particle").get<int>();
    ASSERT_GE(i, 0);
    ASSERT_LT(i, n);
    const double v = 10.0 + 0.1 * i;
    EXPECT_NEAR(e.at("speed_m_per_s").get<double>(), v, 1e-9) << i;  // nothing slowed it
    EXPECT_GT(e.at("x").get<double>(), 5.0) << i;
    EXPECT_NEAR(e.at("y").get<double>(), i, 1e-12) << i;
    // Seen at the first watchdog look (every 50 steps, 0.0125 s) after crossing x = 5.
    const double t = e.at("time").get<double>();
    EXPECT_GE(t, 5.0 / v - 1e-9) << i;
    EXPECT_LT(t, 5.0 / v + 0.0125 + 1e-9) << i;
    EXPECT_GE(t, last_time) << "in the order they were found";
    last_time = t;
  }
}

TEST(DepartureSummary, NoneLeaveNoneListed) {
  ScratchDir dir("departures-none");
  spit(dir / "box.json", R"({
    "name": "box",
    "particles": {"generator": {"region": {"min": [0, 0], "max": [6, 5]}, "count": 40,
                  "median_radius": 0.25, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.4, "seed": 3}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 8], [0, 0], [6, 0], [6, 8]]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.05}},
    "time": {"dt": 2.5e-4, "end": 0.5, "output_interval": 0.05}})");
  const auto r = run_cli(dir, "box.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto p = nlohmann::json::parse(slurp(dir / "out/box/summary.json")).at("particles");
  EXPECT_EQ(p.at("removed"), 0);
  EXPECT_EQ(p.at("departures").at("count"), 0);
  EXPECT_TRUE(p.at("departures").at("first").empty());
  EXPECT_GT(p.at("departures").at("energy_bound_J_per_m").get<double>(), 0.0);  // gravity's work to the domain floor
}

TEST(DepartureSummary, LoneDiskFallingOutOfTheDomainIsADepartureNotABlowUp) {
  // No floor: the disk falls out through the bottom of the default domain (10 m below it). It is found at the
  // next look, lower than the domain's lowest corner, faster than a fall to that corner gives.
  ScratchDir dir("departures-fall");
  spit(dir / "drop.json", R"({
    "name": "drop",
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-3, "end": 3, "output_interval": 0.05}})");
  const auto r = run_cli(dir, "drop.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir / "out/drop/summary.json"));
  EXPECT_EQ(summary.at("watchdog").at("state"), "ok");
  const auto& p = summary.at("particles");
  EXPECT_EQ(p.at("removed"), 1);
  ASSERT_EQ(p.at("departures").at("count"), 1);
  const auto& e = p.at("departures").at("first").at(0);
  EXPECT_EQ(e.at("particle"), 0);
  EXPECT_LT(e.at("y").get<double>(), -10.3);  // the domain's bottom is at y = -10.3 (10 m below the disk's rim)
  EXPECT_NEAR(e.at("speed_m_per_s").get<double>(), 9.81 * e.at("time").get<double>(), 1e-6);  // free fall
}

// The departures so far are part of the run loop's checkpoint block: a run resumed halfway lists the same.
TEST(DepartureSummary, ResumedRunListsTheSameDepartures) {
  ScratchDir dir("departures-resume");
  spit(dir / "column.json", column(30));
  ASSERT_EQ(run_cli(dir, "column.json -o whole").status, 0);
  ASSERT_EQ(run_cli(dir, "column.json -o first --until 0.45").status, 0);
  const auto r = run_cli(dir, "column.json -o second --resume first/checkpoints/final.ckpt");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto whole = nlohmann::json::parse(slurp(dir / "whole/summary.json")).at("particles");
  const auto first = nlohmann::json::parse(slurp(dir / "first/summary.json")).at("particles");
  const auto second = nlohmann::json::parse(slurp(dir / "second/summary.json")).at("particles");
  ASSERT_GT(first.at("departures").at("count").get<int>(), 0) << "some left before the checkpoint";
  ASSERT_LT(first.at("departures").at("count").get<int>(), 30) << "and some after";
  EXPECT_EQ(second.at("departures"), whole.at("departures"));
  EXPECT_EQ(second.at("departures").at("count"), 30);
}

// A scene that continues another lists its own departures; its particles.removed also counts what the
// prerequisite removed (docs/scene-format.md, `domain`).
TEST(DepartureSummary, ContinuedSceneListsOnlyItsOwnDepartures) {
  ScratchDir dir("departures-chain");
  // Disk i leaves at 5 / (10 + 0.1 i) s: the 18 faster than 11.11 m/s (i >= 12) by 0.45 s, in the prerequisite.
  spit(dir / "first.json", column(30));
  spit(dir / "second.json", R"({
    "name": "second",
    "gravity": [0, 0],
    "start": {"from": "first.json", "at": 0.45},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3}},
    "domain": {"min": [-10, -10], "max": [5, 200]},
    "time": {"dt": 2.5e-4, "end": 0.6, "output_interval": 0.05}})");
  const auto r = run_cli(dir, "second.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto p = nlohmann::json::parse(slurp(dir / "out/second/summary.json")).at("particles");
  EXPECT_EQ(p.at("removed"), 30);
  const auto& d = p.at("departures");
  EXPECT_EQ(d.at("count"), 12);
  for (const auto& e : d.at("first")) {
    EXPECT_LT(e.at("particle").get<int>(), 12);
    EXPECT_GT(e.at("time").get<double>(), 0.45);
  }
}

}  // namespace
}  // namespace debrisbox
