#include "app/run_scene.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "analysis/flow_analyses.h"
#include "analysis/series.h"
#include "analysis/wall_probe.h"
#include "app/frame_output.h"
#include "app/progress.h"
#include "app/scene_plan.h"
#include "io/atomic_file.h"
#include "io/checkpoint.h"
#include "plots/plot_figures.h"
#include "scene/scene_error.h"
#include "sim/simulation.h"
#include "sim/watchdog.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// One run of one scene of the chain (the scene asked for, or a prerequisite).
struct RunRequest {
  const ScenePlan* plan = nullptr;
  std::size_t index = 0;              // in plan->chain
  fs::path out_dir;
  fs::path cache_dir;
  double end = 0.0;                   // s
  std::optional<Checkpoint> resume;   // continue this scene from here
  fs::path final_copy;                // also write the final state here (a prerequisite's cache entry)
  bool quiet = false;
  bool top = true;                    // the scene asked for (not a prerequisite)
  bool render = true;                 // frames, video and plots
};

struct RunOutcome {
  int status = kExitDone;
};

std::string num(double v, const char* f = "%.6g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string checkpoint_name(double t) { return "t" + num(t) + ".ckpt"; }

// Default domain: the box of the walls and the root's initial particles, widened on every side by half
// its larger side (at least 10 m), so that a particle leaving it has clearly left the scene.
Domain scene_domain(const Scene& scene, const ParticleState& root) {
  if (scene.domain) return *scene.domain;
  double lx = std::numeric_limits<double>::infinity(), ly = lx, hx = -lx, hy = -lx;
  const auto take = [&](double x, double y, double r) {
    lx = std::min(lx, x - r);
    ly = std::min(ly, y - r);
    hx = std::max(hx, x + r);
    hy = std::max(hy, y + r);
  };
  for (const Wall& w : scene.walls) {
    for (const Vec2d& p : w.points) take(p.x, p.y, 0.0);
  }
  for (std::size_t i = 0; i < root.size(); ++i) take(root.x[i], root.y[i], root.radius[i]);
  const double margin = std::max(10.0, 0.5 * std::max(hx - lx, hy - ly));
  return Domain{{lx - margin, ly - margin}, {hx + margin, hy + margin}};
}

std::string provenance(const ScenePlan& plan, std::size_t index) {
  const Scene& s = plan.chain[index];
  return std::string("debrisbox ") + kVersion + ", scene " + s.name + " (" + s.file + ", hash " +
         plan.hashes[index] + ")";
}

fs::path prerequisite_checkpoint_file(const ScenePlan& plan, std::size_t index, const fs::path& cache_dir) {
  const Scene& scene = plan.chain[index];
  const Scene& prereq = plan.chain[index - 1];
  const std::string when = scene.start->at_end ? std::string("end.ckpt") : checkpoint_name(scene.start->at);
  return cache_dir / (prereq.name + "-" + plan.hashes[index - 1] + "-" + when);
}

RunOutcome run_one(const RunRequest& req);

// The state a chained scene starts from: the prerequisite's checkpoint at start.at, cached by content.
std::optional<Checkpoint> prerequisite_state(const RunRequest& req, int& status) {
  const ScenePlan& plan = *req.plan;
  const Scene& scene = plan.chain[req.index];
  const Scene& prereq = plan.chain[req.index - 1];
  const fs::path file = prerequisite_checkpoint_file(plan, req.index, req.cache_dir);
  if (fs::exists(file)) {
    try {
      Checkpoint c = read_checkpoint(file);
      if (c.scene_hash == plan.hashes[req.index - 1]) {
        if (!req.quiet) {
          std::cerr << "reusing the cached state of " << prereq.name << " at t = " << num(c.time()) << " s ("
                    << file.string() << ")\n";
        }
        return c;
      }
    } catch (const std::exception& e) {
      std::cerr << "ignoring a damaged cache file: " << e.what() << "\n";
    }
  }
  if (!req.quiet) {
    std::cerr << "running the prerequisite " << prereq.file << " to "
              << (scene.start->at_end ? std::string("its end") : "t = " + num(scene.start->at) + " s") << "\n";
  }
  RunRequest pre;
  pre.plan = req.plan;
  pre.index = req.index - 1;
  pre.out_dir = req.cache_dir / (prereq.name + "-" + plan.hashes[req.index - 1]);
  pre.cache_dir = req.cache_dir;
  pre.end = scene.start->at_end ? prereq.time.end : scene.start->at;
  pre.final_copy = file;
  pre.quiet = req.quiet;
  pre.top = false;
  const RunOutcome out = run_one(pre);
  if (out.status != kExitDone) {
    status = out.status;
    return std::nullopt;
  }
  return read_checkpoint(file);
}

nlohmann::json terms_json(const Scene& scene) {
  nlohmann::json t;
  t["water_drag"] = scene.water.has_value();
  t["global_damping"] = scene.damping.has_value();
  bool probes = false;
  for (const Wall& w : scene.walls) probes = probes || w.record_forces;
  t["wall_probes"] = probes;
  return t;
}

RunOutcome run_one(const RunRequest& req) {
  const ScenePlan& plan = *req.plan;
  const Scene& scene = plan.chain[req.index];
  const std::string hash = plan.hashes[req.index];
  const ModelTerms terms = ModelTerms::from_scene(scene);
  const std::vector<WallSegment> segments = build_wall_segments(scene.walls);
  std::vector<std::uint8_t> record(segments.size(), 0);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    record[k] = scene.walls[static_cast<std::size_t>(segments[k].wall)].record_forces ? 1 : 0;
  }

  // The starting state.
  ParticleState state;
  double time_origin = 0.0;
  std::int64_t steps0 = 0;
  std::int64_t removed0 = 0;
  std::vector<PairHistory> pair_hist;
  std::vector<WallHistory> wall_hist;
  Series series;
  std::optional<WatchdogMemory> watchdog_memory;
  if (req.resume) {
    const Checkpoint& c = *req.resume;
    state = checkpoint_state(c, scene.density);
    time_origin = c.time_origin;
    steps0 = c.steps;
    removed0 = c.removed;
    pair_hist = c.pairs;
    wall_hist = c.walls;
    series.set_lines(c.series_lines);
    watchdog_memory = c.watchdog;
  } else if (req.index > 0) {
    int status = kExitDone;
    std::optional<Checkpoint> c = prerequisite_state(req, status);
    if (!c) return {status};
    state = checkpoint_state(*c, scene.density);
    time_origin = scene.start->clock ? *scene.start->clock : c->time();
    removed0 = c->removed;
    pair_hist = c->pairs;  // wall histories belong to the prerequisite's geometry: dropped
  } else {
    state = plan.root_state;
  }

  Simulation sim(terms, segments, record, std::move(state), time_origin, steps0);
  sim.restore_history(pair_hist, wall_hist);
  const Domain domain = scene_domain(scene, plan.root_state);
  Watchdog watchdog(scene.watchdog, plan.limits[req.index].critical);
  if (watchdog_memory) watchdog.restore(*watchdog_memory);

  const double dt = scene.time.dt;
  const std::int64_t end_steps = std::llround((req.end - time_origin) / dt);
  const std::int64_t out_every = std::max<std::int64_t>(1, std::llround(scene.time.output_interval / dt));
  std::vector<std::pair<std::int64_t, fs::path>> checkpoint_at;
  for (double t : scene.output.checkpoints) {
    const std::int64_t k = std::llround((t - time_origin) / dt);
    if (k > steps0 && k <= end_steps) checkpoint_at.emplace_back(k, req.out_dir / "checkpoints" / checkpoint_name(t));
  }

  const std::string prov = provenance(plan, req.index);
  const Vec2d push = scene.analysis ? scene.analysis->flow_direction : scene.output.front_direction;
  std::optional<FlowAnalyses> analyses;
  if (scene.analysis) {
    // Segregation is measured from the assembly at its release: the state the chain's first continued
    // scene started from (for a scene that starts nothing, its own start).
    ParticleState reference = sim.state();
    if (req.index >= 1) {
      reference = checkpoint_state(read_checkpoint(prerequisite_checkpoint_file(plan, 1, req.cache_dir)), scene.density);
    }
    analyses.emplace(scene, std::move(reference));
  }
  std::vector<WallProbe> probes;
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    if (scene.walls[w].record_forces) probes.emplace_back(scene, sim, w, push);
  }
  // The renderer is only initialised when the scene asks for frames (and not for prerequisites).
  std::unique_ptr<FrameOutput> frames;
  if (req.top && req.render && scene.output.frames) {
    const auto& gen = plan.chain.front().particles.generator;
    frames = std::make_unique<FrameOutput>(scene, req.out_dir, push, gen ? gen->boulder_radius : 0.0, prov);
  }
  std::int64_t removed_total = removed0;
  const auto write_series = [&] {
    if (scene.output.series) write_file_atomically(req.out_dir / "series.csv", series.csv(prov));
  };
  const auto snapshot = [&] {
    Checkpoint c = make_checkpoint(sim, scene.name, hash, watchdog.memory(), series.lines());
    c.removed = removed_total;
    return c;
  };

  const auto wall_start = std::chrono::steady_clock::now();
  std::int64_t alive = sim.alive_count();
  const auto fixed_count = static_cast<std::int64_t>(
      std::count(sim.state().fixed.begin(), sim.state().fixed.end(), std::uint8_t{1}));
  double particle_steps = 0.0;
  Progress progress(scene.name, sim.time(), time_origin + static_cast<double>(end_steps) * dt,
                    !req.quiet && stderr_is_terminal());

  std::optional<WatchdogTrip> trip;
  std::optional<Checkpoint> last_good;
  bool stopped = false;  // the scene's /stop condition was met
  const auto observe = [&](bool force_row) {
    const std::int64_t k = sim.steps();
    const bool row = force_row || k % out_every == 0 || k == end_steps;
    if (row || watchdog.due(k)) {
      const std::int64_t gone = sim.remove_outside(domain.min, domain.max);
      if (gone > 0) {
        removed_total += gone;
        alive -= gone;
        watchdog.rebase();
      }
      trip = watchdog.check(sim);
      if (trip) return;
    }
    if (row) {
      for (WallProbe& p : probes) {
        p.row(sim.time());
        p.observe_runup(sim.state(), sim.time());
        if (analyses && p.summary().impact_time >= 0.0) analyses->estimate_wall_load(sim, p.name(), p.base(), p.normal());
      }
      if (analyses) analyses->row(sim);
      series.add(measure_series_row(sim, scene.output.front_direction));
      last_good = snapshot();
      if (scene.stop && sim.time() >= scene.stop->after - 0.5 * dt) {
        const double mobile = static_cast<double>(std::max<std::int64_t>(1, alive - fixed_count));
        stopped = series.last().kinetic_energy / mobile < scene.stop->kinetic_energy_per_particle;
      }
    }
    for (const auto& [step, path] : checkpoint_at) {
      if (step == k) write_checkpoint(path, last_good && last_good->steps == k ? *last_good : snapshot());
    }
  };

  fs::create_directories(req.out_dir);
  if (!req.resume) observe(true);
  if (frames) frames->maybe_capture(sim, sim.steps());
  while (!trip && !stopped && sim.steps() < end_steps) {
    sim.step();
    for (WallProbe& p : probes) p.accumulate(sim);
    if (frames) frames->maybe_capture(sim, sim.steps());
    particle_steps += static_cast<double>(alive);
    observe(false);
    progress.update(sim.time(), sim.steps() - steps0, particle_steps);
  }
  progress.finish(sim.time(), sim.steps() - steps0, particle_steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json frames_json;
  if (frames) {
    // Waiting for the worker to drain is part of the rendering cost, measured apart from the run's time.
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const FrameWorker::Stats st = frames->finish();
      frames_json = {{"frames", st.frames},
                     {"video", frames->video().string()},
                     {"render_seconds", st.render_seconds},
                     {"png_seconds", st.png_seconds},
                     {"video_seconds", st.video_seconds},
                     {"simulation_blocked_seconds", st.submit_wait_seconds},
                     {"drain_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    } catch (const std::exception& e) {
      std::cerr << "warning: frames or video failed: " << e.what() << "\n";
      frames_json = {{"error", e.what()}};
    }
  }

  write_series();
  for (const WallProbe& p : probes) p.write(req.out_dir.string(), prov);
  if (!trip) {
    const Checkpoint final_state = snapshot();
    write_checkpoint(req.out_dir / "checkpoints" / "final.ckpt", final_state);
    if (!req.final_copy.empty()) write_checkpoint(req.final_copy, final_state);
  }
  if (trip && last_good) write_checkpoint(req.out_dir / "checkpoints" / "last_good.ckpt", *last_good);

  const double simulated = sim.time() - (time_origin + static_cast<double>(steps0) * dt);
  nlohmann::json summary;
  summary["program"] = "debrisbox";
  summary["version"] = kVersion;
  summary["scene"] = {{"name", scene.name}, {"file", scene.file}, {"hash", hash}};
  if (scene.start) summary["scene"]["start"] = {{"from", scene.start->from}, {"at", scene.start->at}};
  summary["particles"] = {{"count", sim.state().size()}, {"alive", sim.alive_count()}, {"removed", removed_total},
                          {"fixed", std::count(sim.state().fixed.begin(), sim.state().fixed.end(), 1)}};
  summary["wall_segments"] = segments.size();
  summary["time"] = {{"dt", dt},
                     {"critical_dt", plan.limits[req.index].critical},
                     {"dt_ratio", dt / plan.limits[req.index].critical},
                     {"from", time_origin + static_cast<double>(steps0) * dt},
                     {"to", sim.time()}};
  summary["steps"] = sim.steps() - steps0;
  summary["stopped_by"] = stopped ? "stop condition" : trip ? "watchdog" : "end time";
  summary["wall_time_s"] = wall;
  summary["particle_steps_per_s"] = wall > 0.0 ? particle_steps / wall : 0.0;
  summary["real_time_factor"] = wall > 0.0 ? simulated / wall : 0.0;
  summary["terms"] = terms_json(scene);
  if (!frames_json.is_null()) summary["frames"] = frames_json;
  if (trip) {
    summary["watchdog"] = {{"state", "tripped"},
                           {"reason", trip->reason},
                           {"particle", trip->particle},
                           {"x", trip->x},
                           {"y", trip->y},
                           {"time", trip->time},
                           {"message", trip->message},
                           {"last_good_checkpoint",
                            last_good ? (req.out_dir / "checkpoints" / "last_good.ckpt").string() : ""}};
  } else {
    summary["watchdog"] = {{"state", "ok"}};
  }
  if (!series.lines().empty()) {
    const SeriesRow& r = series.last();
    summary["final"] = {{"kinetic_energy", r.kinetic_energy}, {"mean_speed", r.mean_speed},
                        {"max_speed", r.max_speed},        {"front", r.front},
                        {"contacts", r.contacts},          {"max_overlap_ratio", r.max_overlap_ratio}};
  }
  if (analyses) analyses->write(sim, req.out_dir.string(), prov, summary);
  for (const WallProbe& p : probes) {
    const WallProbeSummary w = p.summary();
    summary["walls"][w.wall] = {{"impact_time", w.impact_time},
                                {"peak_normal_force_N_per_m", w.peak_normal_force},
                                {"peak_time", w.peak_time},
                                {"peak_moment_Nm_per_m", w.peak_moment},
                                {"mean_normal_force_after_impact_N_per_m", w.mean_normal_force_after_impact},
                                {"mean_moment_after_impact_Nm_per_m", w.mean_moment_after_impact},
                                {"max_runup_m", w.max_runup},
                                {"max_runup_time", w.max_runup_time},
                                {"max_rising_speed_m_per_s", w.max_rising_speed},
                                {"max_falling_speed_m_per_s", w.max_falling_speed},
                                {"ran_up_and_fell_back", w.ran_up_and_fell_back}};
  }
  summary["settings"] = nlohmann::json::parse(scene.canonical_json);
  write_file_atomically(req.out_dir / "summary.json", summary.dump(2) + "\n");
  if (req.top && req.render && !trip) {
    // The paper's figures from the CSVs just written (gnuplot); a missing gnuplot costs the plots, not the run.
    try {
      const std::vector<PlotResult> plots = plot_run(req.out_dir.string());
      if (!req.quiet && !plots.empty()) {
        std::cerr << plots.size() << " plots in " << (req.out_dir / "plots").string() << "\n";
      }
    } catch (const std::exception& e) {
      std::cerr << "warning: no plots: " << e.what() << "\n";
    }
  }

  if (trip) {
    std::cerr << scene.file << ": " << trip->message << "\n";
    if (last_good) {
      std::cerr << "last good state (t = " << num(last_good->time()) << " s): "
                << (req.out_dir / "checkpoints" / "last_good.ckpt").string() << "\n";
    }
    return {kExitWatchdog};
  }
  if (req.top && !req.quiet) {
    std::printf("%s: %lld steps to t = %s s, %zu particles (%lld removed), %.2f s wall, %.3g M particle-steps/s, "
                "%.3g x real time -> %s\n",
                scene.name.c_str(), static_cast<long long>(sim.steps() - steps0), num(sim.time()).c_str(),
                sim.state().size(), static_cast<long long>(removed_total), wall,
                wall > 0 ? particle_steps / wall / 1e6 : 0.0, wall > 0 ? simulated / wall : 0.0,
                req.out_dir.string().c_str());
    if (summary.contains("analysis") && summary["analysis"].contains("deposit")) {
      const nlohmann::json& d = summary["analysis"]["deposit"];
      std::printf("deposit at t = %s s: length %.1f m, max thickness %.1f m (paper at 18 s: %.1f m, %.1f m)%s\n",
                  num(d["time"].get<double>()).c_str(), d["length_m"].get<double>(), d["max_thickness_m"].get<double>(),
                  d["paper_length_m"].get<double>(), d["paper_max_thickness_m"].get<double>(),
                  d["settled"].get<bool>() ? "" : "; the head is still moving");
    }
    const nlohmann::json walls = summary.contains("walls") ? summary.at("walls") : nlohmann::json::object();
    for (auto it = walls.begin(); it != walls.end(); ++it) {
      const std::string name = it.key();
      const nlohmann::json& w = it.value();
      std::printf("wall %s: first impact at %s s, peak normal force %.3g N/m, mean after impact %.3g N/m, peak base "
                  "moment %.3g N m/m, run-up %.1f m\n",
                  name.c_str(), num(w["impact_time"].get<double>()).c_str(), w["peak_normal_force_N_per_m"].get<double>(),
                  w["mean_normal_force_after_impact_N_per_m"].get<double>(), w["peak_moment_Nm_per_m"].get<double>(),
                  w["max_runup_m"].get<double>());
    }
  }
  return {kExitDone};
}

}  // namespace

int run_command(const RunOptions& options) {
  ScenePlan plan;
  RunRequest req;
  try {
    plan = plan_scene(options.scene_file, options.overrides);
    const Scene& scene = plan.scene();
    req.plan = &plan;
    req.index = plan.chain.size() - 1;
    req.out_dir = options.output_dir.empty() ? fs::path("out") / scene.name : fs::path(options.output_dir);
    req.cache_dir = options.cache_dir.empty() ? fs::path("out") / ".cache" : fs::path(options.cache_dir);
    req.end = scene.time.end;
    req.quiet = options.quiet;
    req.render = !options.no_render;
    const double start = scene.start ? scene.start->at : 0.0;
    if (options.until) {
      if (!(*options.until > start)) {
        throw SceneError(options.scene_file, "--until", "a time after the start (" + num(start) + " s)",
                         num(*options.until) + " s");
      }
      req.end = *options.until;
    }
    if (!options.resume.empty()) {
      Checkpoint c;
      try {
        c = read_checkpoint(options.resume);
      } catch (const std::exception& e) {
        throw SceneError(options.resume, "--resume", "a readable debrisbox checkpoint", e.what());
      }
      if (c.scene_hash != plan.hash()) {
        throw SceneError(options.resume, "--resume",
                         "a checkpoint of this scene (hash " + plan.hash() + ", program " + kVersion + ")",
                         "a checkpoint of scene " + c.scene_name + " (hash " + c.scene_hash + ", program " +
                             c.program_version + ")");
      }
      if (!(req.end > c.time())) {
        throw SceneError(options.resume, "--resume", "a checkpoint before the end time " + num(req.end) + " s",
                         "t = " + num(c.time()) + " s");
      }
      req.resume = std::move(c);
    }
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return run_one(req).status;
}

}  // namespace debrisbox
