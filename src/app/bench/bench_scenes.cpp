#include "app/bench/bench_scenes.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "model/scene_particles.h"
#include "model/wall_segments.h"
#include "scene/load_scene.h"
#include "sim/model_terms.h"
#include "sim/simulation.h"

namespace debrisbox {

namespace {

constexpr double kSlope = 30.0 * M_PI / 180.0;

nlohmann::json log_normal_generator(int n, Vec2d min, Vec2d max) {
  return {{"region", {{"min", {min.x, min.y}}, {"max", {max.x, max.y}}}},
          {"count", n},
          {"median_radius", 0.3},
          {"sigma", 0.25},
          {"min_radius", 0.15},
          {"max_radius", 0.6},
          {"seed", 7}};
}

nlohmann::json table1_contact() {
  return {{"particle_particle", {{"kn", 9e6}, {"ks", 3e6}, {"mu", 0.1}, {"eta_n", 2e3}, {"eta_s", 1e3}}},
          {"particle_wall", {{"kn", 9e6}, {"ks", 3e6}, {"mu", 0.1}, {"restitution", 0.05}}}};
}

}  // namespace

std::string box_scene_json(const BoxScene& box) {
  const double w = box.width, h = box.height;
  nlohmann::json j = {
      {"name", "bench"},
      {"particles", {{"generator", log_normal_generator(box.n, {0.0, 0.0}, {w, h})}}},
      {"geometry",
       {{"walls",
         {{{"name", "floor"}, {"points", {{0.0, h}, {0.0, 0.0}, {box.floor_length, 0.0}}}},
          {{"name", "gate"}, {"points", {{w, 0.0}, {w, h}}}}}}}},
      {"contact", table1_contact()},
      {"time", {{"dt", kBenchDt}, {"end", 100.0}, {"output_interval", 0.05}}}};
  if (box.water) {
    j["water"] = {{"density", 1500},
                  {"drag_coefficients",
                   {{{"below_radius", 0.5}, {"cd", 0.70}}, {{"below_radius", 0.75}, {"cd", 0.66}}, {{"cd", 0.80}}}}};
  }
  return j.dump();
}

BenchSetup settle_box(int n) {
  BenchSetup b;
  // Settled packing ~0.8 of log-normal disks (mean r^2 ~ 0.1 m^2): solid area n * 0.31 m^2; a block
  // twice as wide as high. Generated loose (random sequential addition, packing ~0.45) in a taller box.
  const double settled_area = n * 0.39;
  b.width = std::sqrt(2.0 * settled_area);
  const double height = 1.9 * settled_area / b.width;
  b.height = height;
  b.scene = load_scene_text(box_scene_json({n, b.width, height, 12.0 * b.width}), "bench.json");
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

std::string pile_box_json(const BenchSetup& pile, double end) {
  const double w = pile.width, h = pile.height, lo = -3.0;
  // The walls take the disks' own dashpots: one law (constant eta_n, eta_s) for every contact in both programs.
  nlohmann::json contact = table1_contact();
  contact["particle_wall"] = contact["particle_particle"];
  const nlohmann::json walls = {{{"name", "left"}, {"points", {{0.0, lo}, {0.0, h + 3.0}}}},
                                {{"name", "floor"}, {"points", {{lo, 0.0}, {w + 3.0, 0.0}}}},
                                {{"name", "gate"}, {"points", {{w, lo}, {w, h + 3.0}}}}};
  const nlohmann::json j = {
      {"name", "bench_pile"},
      {"particles", {{"generator", log_normal_generator(static_cast<int>(pile.settled.size()), {0.0, 0.0}, {w, h})}}},
      {"geometry", {{"walls", walls}}},
      {"contact", contact},
      {"domain", {{"min", {-1.0, -1.0}}, {"max", {w + 1.0, h + 1.0}}}},
      {"time", {{"dt", kBenchDt}, {"end", end}, {"output_interval", end}}}};
  return j.dump();
}

std::string bed_flow_json(int n, double seconds, double end) {
  // The loose block (packing ~0.45, as the box's) 10 m deep; the front runs at most as fast as a frictionless
  // slide, 1/2 g sin(30°) t², so the bed reaches that far ahead of it (and 5 m behind the block).
  constexpr double kDepth = 10.0, kBedRadius = 0.25;
  const double length = 1.9 * 0.39 * n / kDepth;
  const double bed_end = length + 0.5 * 9.81 * std::sin(kSlope) * seconds * seconds + 10.0;
  nlohmann::json bed = nlohmann::json::array();
  for (double x = -5.0; x <= bed_end; x += 2.0 * kBedRadius) {
    bed.push_back({{"position", {x, 0.0}}, {"radius", kBedRadius}, {"fixed", true}});
  }
  const nlohmann::json j = {
      {"name", "bench_bed_flow"},
      {"gravity", {9.81 * std::sin(kSlope), -9.81 * std::cos(kSlope)}},
      {"particles", {{"list", bed}, {"generator", log_normal_generator(n, {0.0, kBedRadius}, {length, kDepth})}}},
      {"contact", table1_contact()},
      {"domain", {{"min", {-10.0, -5.0}}, {"max", {bed_end + 5.0, kDepth + 40.0}}}},
      {"time", {{"dt", kBenchDt}, {"end", end}, {"output_interval", end}}}};
  return j.dump();
}

}  // namespace debrisbox
