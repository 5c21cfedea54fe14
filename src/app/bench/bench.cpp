#include "app/bench/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "app/bench/bench_frames.h"
#include "app/bench/bench_lammps.h"
#include "app/bench/bench_scenes.h"
#include "app/chain/scene_plan.h"
#include "io/atomic_file.h"
#include "io/table_writer.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"
#include "version.h"

namespace debrisbox {

namespace {

using Clock = std::chrono::steady_clock;

double touching_per_particle(const Simulation& sim) {
  return static_cast<double>(sim.measure_contacts().touching) / static_cast<double>(sim.alive_count());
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
  const BoxScene wet{static_cast<int>(b.settled.size()), b.width, b.height, 12.0 * b.width, true};
  Scene scene = b.scene;
  if (water) {
    scene = load_scene_text(box_scene_json(wet), "bench.json");
    scene.integration = b.scene.integration;
  }
  ModelTerms terms = ModelTerms::from_scene(scene);
  const double theta = 30.0 * M_PI / 180.0;
  terms.gravity = {9.81 * std::sin(theta), -9.81 * std::cos(theta)};
  std::vector<Wall> walls = {scene.walls.front()};  // the gate is gone
  return Simulation(terms, build_wall_segments(walls), b.settled, 0.0, 0);
}

// --csv FILE: a provenance line, then a row per case measured.
std::string bench_csv(const std::vector<BenchResult>& results, const std::string& scheme) {
  TableText csv(
      TableWriter({text_column("case"), integer_column("n"), number_column("particle_steps_per_s", "1/s", "%.6g"),
                   number_column("contacts_per_particle", "1", "%.4g"),
                   number_column("proxy_moves_per_particle_step", "1", "%.6g"), integer_column("steps")}));
  for (const BenchResult& r : results) {
    csv.add({r.name, r.n, r.particle_steps_per_s, r.contacts_per_particle, r.proxy_moves_per_particle_step, r.steps});
  }
  return csv_comments({std::string("debrisbox ") + kVersion + " bench, " + scheme + " velocity scheme"}) + csv.text();
}

VsLammpsOptions vs_lammps_options(const BenchOptions& o) {
  VsLammpsOptions v;
  v.sizes = o.sizes;
  if (!o.cases.empty()) v.cases = o.cases;
  v.steps = o.steps;
  v.repetitions = o.repetitions;
  v.csv = o.csv;
  return v;
}

}  // namespace

int bench_command(const BenchOptions& given) {
  if (given.vs_lammps) return bench_vs_lammps(vs_lammps_options(given));
  BenchOptions options = given;
  if (options.cases.empty()) options.cases = {"collapse", "pile"};
  const auto wants = [&](const std::string& c) {
    return std::find(options.cases.begin(), options.cases.end(), c) != options.cases.end();
  };
  for (const std::string& c : options.cases) {
    if (c != "pile" && c != "collapse" && c != "frames") {
      std::fprintf(stderr, "error: --case: expected collapse, pile or frames, found \"%s\"\n", c.c_str());
      return 2;
    }
  }
  VelocityScheme scheme = VelocityScheme::semi_implicit;
  if (options.scheme == "lagged") {
    scheme = VelocityScheme::lagged;
  } else if (options.scheme != "semi_implicit") {
    std::fprintf(stderr, "error: --scheme: expected semi_implicit or lagged, found \"%s\"\n", options.scheme.c_str());
    return 2;
  }
  if (wants("frames")) {
    std::printf("debrisbox %s bench, ", kVersion);
    bench_frames(options.min_seconds);
    if (!wants("pile") && !wants("collapse")) return 0;
  }
  std::printf("debrisbox %s bench: one core, Table 1 law, %s velocity scheme, log-normal disks (median r 0.3 m)\n",
              kVersion, options.scheme.c_str());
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
    BenchSetup b = settle_box(n);
    b.scene.integration.scheme = scheme;  // the settling before is not measured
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
  if (!options.csv.empty()) write_file_atomically(options.csv, bench_csv(results, options.scheme));
  return 0;
}

}  // namespace debrisbox
