#include "app/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "app/bench_frames.h"
#include "app/scene_plan.h"
#include "io/atomic_file.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"
#include "version.h"

namespace debrisbox {

namespace {

using Clock = std::chrono::steady_clock;

// A box of log-normal disks (median 0.3 m, sigma 0.25, clip 0.15..0.6 m, Table 1 law), generated loose
// over a floor W long and settled under gravity: the "pile". Releasing its downstream gate under gravity
// tilted by 30 degrees gives the "collapse", a dense granular flow down a slope.
struct BenchSetup {
  Scene scene;
  ParticleState settled;
  double width = 0.0;
  double height = 0.0;
};

std::string box_scene_json(int n, double width, double height, bool water) {
  const double floor_length = 12.0 * width;
  nlohmann::json j = {
      {"name", "bench"},
      {"particles",
       {{"generator",
         {{"region", {{"min", {0.0, 0.0}}, {"max", {width, height}}}},
          {"count", n},
          {"median_radius", 0.3},
          {"sigma", 0.25},
          {"min_radius", 0.15},
          {"max_radius", 0.6},
          {"seed", 7}}}}},
      {"geometry",
       {{"walls",
         {{{"name", "floor"}, {"points", {{0.0, height}, {0.0, 0.0}, {floor_length, 0.0}}}},
          {{"name", "gate"}, {"points", {{width, 0.0}, {width, height}}}}}}}},
      {"contact",
       {{"particle_particle", {{"kn", 9e6}, {"ks", 3e6}, {"mu", 0.1}, {"eta_n", 2e3}, {"eta_s", 1e3}}},
        {"particle_wall", {{"kn", 9e6}, {"ks", 3e6}, {"mu", 0.1}, {"restitution", 0.05}}}}},
      {"time", {{"dt", 2.5e-4}, {"end", 100.0}, {"output_interval", 0.05}}}};
  if (water) {
    j["water"] = {{"density", 1500},
                  {"drag_coefficients",
                   {{{"below_radius", 0.5}, {"cd", 0.70}}, {{"below_radius", 0.75}, {"cd", 0.66}}, {{"cd", 0.80}}}}};
  }
  return j.dump();
}

double touching_per_particle(const Simulation& sim) {
  return static_cast<double>(sim.measure_contacts().touching) / static_cast<double>(sim.alive_count());
}

BenchSetup settle_box(int n) {
  BenchSetup b;
  // Settled packing ~0.8 of log-normal disks (mean r^2 ~ 0.1 m^2): solid area n * 0.31 m^2; a block
  // twice as wide as high. Generated loose (random sequential addition, packing ~0.45) in a taller box.
  const double settled_area = n * 0.39;
  b.width = std::sqrt(2.0 * settled_area);
  const double height = 1.9 * settled_area / b.width;
  b.height = height;
  b.scene = load_scene_text(box_scene_json(n, b.width, height, false), "bench.json");
  ParticleState state = initial_state(b.scene);
  // Settling is not measured: a larger step and strong global damping bring the pile to rest quickly.
  ModelTerms terms = ModelTerms::from_scene(b.scene);
  terms.dt = 1.5e-3;
  terms.damping = GlobalDamping{2e3, 50.0};
  Simulation sim(terms, build_wall_segments(b.scene.walls), std::move(state), 0.0, 0);
  // Fall, then settle until the mean speed is below 1 cm/s (at most 15 s more).
  const double fall = std::sqrt(2.0 * height / 9.81);
  const auto fall_steps = static_cast<std::int64_t>(fall / terms.dt);
  for (std::int64_t k = 0; k < fall_steps; ++k) sim.step();
  for (int chunk = 0; chunk < 100; ++chunk) {
    for (int k = 0; k < 100; ++k) sim.step();
    double speed = 0.0;
    const ParticleState& s = sim.state();
    for (std::size_t i = 0; i < s.size(); ++i) speed += std::hypot(s.vx[i], s.vy[i]);
    if (speed / static_cast<double>(s.size()) < 0.01) break;
  }
  b.settled = sim.state();
  for (std::size_t i = 0; i < b.settled.size(); ++i) b.settled.vx[i] = b.settled.vy[i] = b.settled.omega[i] = 0.0;
  return b;
}

struct BenchResult {
  std::string name;
  int n = 0;
  double particle_steps_per_s = 0.0;
  double contacts_per_particle = 0.0;
  double proxy_moves_per_particle_step = 0.0;
  std::int64_t steps = 0;
};

BenchResult measure(const std::string& name, Simulation& sim, double min_seconds, int fixed_steps,
                    std::int64_t warmup) {
  for (std::int64_t k = 0; k < warmup; ++k) sim.step();
  BenchResult r;
  r.name = name;
  r.n = static_cast<int>(sim.alive_count());
  const double c0 = touching_per_particle(sim);
  const std::int64_t moves0 = sim.detector().proxy_moves();
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  std::int64_t steps = 0;
  while (fixed_steps > 0 ? steps < fixed_steps : (elapsed < min_seconds || steps < 100)) {
    for (int k = 0; k < 50; ++k) sim.step();
    steps += 50;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  r.steps = steps;
  r.particle_steps_per_s = static_cast<double>(steps) * r.n / elapsed;
  r.contacts_per_particle = 0.5 * (c0 + touching_per_particle(sim));
  r.proxy_moves_per_particle_step =
      static_cast<double>(sim.detector().proxy_moves() - moves0) / (static_cast<double>(steps) * r.n);
  return r;
}

Simulation collapse(const BenchSetup& b, bool water) {
  Scene scene = water ? load_scene_text(box_scene_json(static_cast<int>(b.settled.size()), b.width, b.height, true),
                                        "bench.json")
                      : b.scene;
  ModelTerms terms = ModelTerms::from_scene(scene);
  const double theta = 30.0 * M_PI / 180.0;
  terms.gravity = {9.81 * std::sin(theta), -9.81 * std::cos(theta)};
  std::vector<Wall> walls = {scene.walls.front()};  // the gate is gone
  return Simulation(terms, build_wall_segments(walls), b.settled, 0.0, 0);
}

}  // namespace

int bench_command(const BenchOptions& options) {
  const auto wants = [&](const std::string& c) {
    return std::find(options.cases.begin(), options.cases.end(), c) != options.cases.end();
  };
  for (const std::string& c : options.cases) {
    if (c != "pile" && c != "collapse" && c != "frames") {
      std::fprintf(stderr, "error: --case: expected collapse, pile or frames, found \"%s\"\n", c.c_str());
      return 2;
    }
  }
  if (wants("frames")) {
    std::printf("debrisbox %s bench, ", kVersion);
    bench_frames(options.min_seconds);
    if (!wants("pile") && !wants("collapse")) return 0;
  }
  std::printf("debrisbox %s bench: one core, Table 1 law, log-normal disks (median r 0.3 m)\n", kVersion);
  std::printf("(contacts/N: touching contacts per particle; the coordination number is twice that)\n");
  std::printf("%-16s %8s %14s %12s %14s %8s\n", "case", "N", "M p-steps/s", "contacts/N", "moves/p-step", "steps");
  std::vector<BenchResult> results;
  const auto report = [&](const BenchResult& r) {
    std::printf("%-16s %8d %14.3f %12.2f %14.4f %8lld\n", r.name.c_str(), r.n, r.particle_steps_per_s / 1e6,
                r.contacts_per_particle, r.proxy_moves_per_particle_step, static_cast<long long>(r.steps));
    std::fflush(stdout);
    results.push_back(r);
  };
  for (int n : options.sizes) {
    const BenchSetup b = settle_box(n);
    if (wants("pile")) {
      const auto sim = make_simulation(b.scene, b.settled);
      report(measure("pile", *sim, options.min_seconds, options.steps, 200));
    }
    if (wants("collapse")) {
      // Measured after 0.5 s of flow, when the front has spread and contacts are ~1.5 per particle.
      Simulation dry = collapse(b, false);
      report(measure("collapse", dry, options.min_seconds, options.steps, 2000));
      Simulation wet = collapse(b, true);
      report(measure("collapse+water", wet, options.min_seconds, options.steps, 2000));
    }
  }
  if (!options.csv.empty()) {
    std::string csv = std::string("# debrisbox ") + kVersion + " bench\ncase,n,particle_steps_per_s,contacts_per_particle,"
                      "proxy_moves_per_particle_step,steps\n";
    for (const BenchResult& r : results) {
      char line[256];
      std::snprintf(line, sizeof line, "%s,%d,%.6g,%.4g,%.6g,%lld\n", r.name.c_str(), r.n, r.particle_steps_per_s,
                    r.contacts_per_particle, r.proxy_moves_per_particle_step, static_cast<long long>(r.steps));
      csv += line;
    }
    write_file_atomically(options.csv, csv);
  }
  return 0;
}

}  // namespace debrisbox
