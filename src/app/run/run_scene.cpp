#include "app/run/run_scene.h"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "app/chain/chain_overrides.h"
#include "app/chain/scene_plan.h"
#include "app/report/run_report.h"
#include "app/run/frame_output.h"
#include "app/run/interrupt.h"
#include "app/run/output_folder.h"
#include "app/run/progress.h"
#include "app/run/resume.h"
#include "app/run/run_loop.h"
#include "app/run/vtk_output.h"
#include "common/format.h"
#include "common/scene_error.h"
#include "io/atomic_file.h"
#include "io/states/checkpoint.h"
#include "model/perturbation.h"
#include "observers/flow_analyses.h"
#include "observers/lesson_measures.h"
#include "observers/series.h"
#include "observers/wall_probe.h"
#include "plots/plot_figures.h"
#include "sim/checkpoint_state.h"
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
  std::optional<ResumeChoice> resume; // continue this scene from here
  fs::path final_copy;                // also write the final state here (a prerequisite's cache entry)
  bool quiet = false;
  bool top = true;                    // the scene asked for (not a prerequisite)
  bool render = true;                 // frames, video and plots
  double checkpoint_every = 60.0;     // s of wall time: the scene asked for's, for its prerequisites too
  std::vector<std::string> sets;      // the --set overrides as given (the scene asked for's summary records them)

  const Scene& scene() const { return plan->chain[index]; }
  const std::string& hash() const { return plan->hashes[index]; }
};

// The state a run starts from.
struct StartState {
  ParticleState particles;
  double time_origin = 0.0;
  std::int64_t steps = 0;
  std::int64_t removed = 0;
  std::vector<PairHistory> pairs;
  std::vector<WallHistory> walls;
  // The velocities half a step on (the semi-implicit scheme's; empty: the first step takes the state's).
  struct {
    std::vector<double> vx, vy, omega;
  } step_velocity;
};

std::string provenance(const RunRequest& req) {
  const Scene& s = req.scene();
  return std::string("debrisbox ") + kVersion + ", scene " + s.name + " (" + s.file + ", hash " + req.hash() + ")";
}

fs::path prerequisite_checkpoint_file(const ScenePlan& plan, std::size_t index, const fs::path& cache_dir) {
  const Scene& scene = plan.chain[index];
  const Scene& prereq = plan.chain[index - 1];
  const std::string when = scene.start->at_end ? std::string("end.ckpt") : checkpoint_file_name(scene.start->at);
  return cache_dir / (prereq.name + "-" + plan.hashes[index - 1] + "-" + when);
}

// A prerequisite's cached state, when the cache holds a sound one.
std::optional<Checkpoint> cached_state(const fs::path& file, const std::string& hash) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  try {
    Checkpoint c = read_checkpoint(file);
    if (c.scene_hash == hash) return c;
  } catch (const std::exception& e) {
    std::cerr << "ignoring a damaged cache file: " << e.what() << "\n";
  }
  return std::nullopt;
}

int run_one(const RunRequest& req);

// The state a chained scene starts from: the prerequisite's checkpoint at start.at, cached by content.
std::optional<Checkpoint> prerequisite_state(const RunRequest& req, int& status) {
  const ScenePlan& plan = *req.plan;
  const Scene& scene = req.scene();
  const Scene& prereq = plan.chain[req.index - 1];
  const fs::path file = prerequisite_checkpoint_file(plan, req.index, req.cache_dir);
  if (std::optional<Checkpoint> c = cached_state(file, plan.hashes[req.index - 1])) {
    if (!req.quiet) {
      std::cerr << "reusing the cached state of " << prereq.name << " at t = " << format_double(c->time()) << " s ("
                << file.string() << ")\n";
    }
    return c;
  }
  if (!req.quiet) {
    std::cerr << "running the prerequisite " << prereq.file << " to "
              << (scene.start->at_end ? std::string("its end") : "t = " + format_double(scene.start->at) + " s") << "\n";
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
  pre.checkpoint_every = req.checkpoint_every;
  status = run_one(pre);
  if (status != kExitDone) return std::nullopt;
  return read_checkpoint(file);
}

// The particles' materials are not in checkpoints: they are the root's, as the plan gives them to this scene.
StartState from_checkpoint(const Checkpoint& c, const RunRequest& req) {
  StartState s;
  s.particles = checkpoint_state(c, req.scene().density);
  s.particles.material = req.plan->materials[req.index];
  s.time_origin = c.time_origin;
  s.steps = c.steps;
  s.removed = c.removed;
  s.pairs = c.pairs;
  s.walls = c.walls;
  s.step_velocity = {c.vx_step, c.vy_step, c.omega_step};
  return s;
}

// Resumed: the checkpoint. A chained scene: its prerequisite's state, with this scene's clock, without the wall
// histories (they belong to the prerequisite's geometry) and moved by its particles.perturbation when it has
// one (a root scene's is in its own particles, model/scene_particles.h). The root: its own particles.
std::optional<StartState> start_state(const RunRequest& req, int& status) {
  if (req.resume) return from_checkpoint(req.resume->checkpoint, req);
  if (req.index == 0) {
    StartState s;
    s.particles = req.plan->root_state;
    return s;
  }
  std::optional<Checkpoint> c = prerequisite_state(req, status);
  if (!c) return std::nullopt;
  StartState s = from_checkpoint(*c, req);
  const Scene& scene = req.scene();
  s.time_origin = scene.start->clock ? *scene.start->clock : c->time();
  s.steps = 0;
  s.walls.clear();
  if (scene.particles.perturbation) perturb_particles(*scene.particles.perturbation, s.particles);
  return s;
}

std::unique_ptr<Simulation> started_simulation(const Scene& scene, StartState start) {
  auto sim = make_simulation(scene, std::move(start.particles), start.time_origin, start.steps);
  sim->restore_history(start.pairs, start.walls);
  auto& [vx, vy, omega] = start.step_velocity;
  sim->restore_step_velocity(std::move(vx), std::move(vy), std::move(omega));
  sim->restore_removed(start.removed);
  return sim;
}

// Segregation is measured from the assembly at its release: the state the chain's first continued scene
// started from (for a scene that starts nothing, its own start). A resumed run restores it instead.
ParticleState segregation_reference(const RunRequest& req, const Simulation& sim) {
  if (req.resume) return {};
  if (req.index == 0) return sim.state();
  return checkpoint_state(read_checkpoint(prerequisite_checkpoint_file(*req.plan, 1, req.cache_dir)),
                          req.scene().density);
}

// The observers of a run, in the order the loop calls them.
void add_observers(RunLoop& loop, const RunRequest& req, const Simulation& sim) {
  const Scene& scene = req.scene();
  const std::string prov = provenance(req);
  const Vec2d push = scene.analysis ? scene.analysis->flow_direction : scene.output.front_direction;
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    if (scene.walls[w].record_forces) loop.add(std::make_unique<WallProbe>(scene, sim, w, push, req.out_dir, prov));
  }
  if (scene.analysis) {
    loop.add(std::make_unique<FlowAnalyses>(scene, segregation_reference(req, sim), req.out_dir, prov));
  }
  if (scene.lesson && req.top) loop.add(make_lesson_measure(LessonContext{scene, req.out_dir, prov}));
  const fs::path series_file = scene.output.series ? req.out_dir / "series.csv" : fs::path();
  loop.add(std::make_unique<Series>(series_file, prov, scene.output.front_direction));
  const auto& gen = req.plan->chain.front().particles.generator;
  const double boulder_radius = gen ? gen->boulder_radius : 0.0;
  const fs::path resumed_from = req.resume ? req.resume->run_dir : fs::path();
  // The renderer is only initialised when the scene asks for frames (and not for prerequisites).
  if (req.top && req.render && scene.output.frames) {
    loop.add(std::make_unique<FrameOutput>(scene, req.out_dir, push, boulder_radius, prov, resumed_from));
  }
  // ParaView files, as the frames only for the scene asked for; not drawings, so --no-render keeps them.
  if (req.top && scene.output.vtk) {
    loop.add(std::make_unique<VtkOutput>(scene, req.out_dir, scene_radius_classes(scene, boulder_radius), prov,
                                         resumed_from));
  }
  loop.add(std::make_unique<Progress>(scene.name, sim, req.end, !req.quiet && stderr_is_terminal()));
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

nlohmann::json watchdog_json(const RunResult& result, const fs::path& last_good) {
  if (!result.trip) return {{"state", "ok"}};
  const WatchdogTrip& t = *result.trip;
  return {{"state", "tripped"}, {"reason", t.reason}, {"particle", t.particle}, {"x", t.x},
          {"y", t.y},           {"time", t.time},     {"message", t.message},   {"last_good_checkpoint", last_good.string()}};
}

// The particles that left the domain: how many, and the first 100 with where, when and how fast.
nlohmann::json departures_json(const Departures& departures) {
  nlohmann::json list = nlohmann::json::array();
  for (const Departure& d : departures.list()) {
    if (list.size() == 100) break;
    list.push_back({{"particle", d.particle}, {"time", d.time}, {"x", d.x}, {"y", d.y}, {"speed_m_per_s", d.speed}});
  }
  return {{"count", departures.list().size()}, {"first", list}, {"energy_bound_J_per_m", departures.energy_bound()}};
}

// What describes this process rather than the results: a resumed run differs here, and only here.
nlohmann::json process_json(const RunRequest& req, const RunResult& result, const Simulation& sim) {
  const double wall = result.wall_seconds;
  const double simulated = static_cast<double>(result.steps) * sim.terms().dt;
  nlohmann::json p = {{"wall_time_s", wall},
                      {"cpu_time_s", result.cpu_seconds},
                      {"steps", result.steps},
                      {"particle_steps_per_s", wall > 0.0 ? result.particle_steps / wall : 0.0},
                      {"real_time_factor", wall > 0.0 ? simulated / wall : 0.0}};
  if (req.resume) p["resumed_from"] = {{"checkpoint", req.resume->file.string()}, {"time", req.resume->checkpoint.time()}};
  return p;
}

nlohmann::json summary_json(const RunRequest& req, const Simulation& sim, const RunResult& result,
                            const fs::path& last_good) {
  const Scene& scene = req.scene();
  const ScenePlan& plan = *req.plan;
  nlohmann::json summary;
  summary["program"] = "debrisbox";
  summary["version"] = kVersion;
  summary["scene"] = {{"name", scene.name}, {"file", scene.file}, {"hash", req.hash()}};
  if (req.top) summary["scene"]["overrides"] = req.sets;
  if (scene.start) summary["scene"]["start"] = {{"from", scene.start->from}, {"at", scene.start->at}};
  const ParticleState& s = sim.state();
  summary["particles"] = {{"count", s.size()}, {"alive", sim.alive_count()}, {"removed", sim.removed()},
                          {"fixed", std::count(s.fixed.begin(), s.fixed.end(), 1)}};
  summary["wall_segments"] = sim.segments().size();
  const double critical = plan.limits[req.index].critical;
  summary["time"] = {{"dt", scene.time.dt}, {"critical_dt", critical}, {"dt_ratio", scene.time.dt / critical},
                     {"from", sim.time_origin()}, {"to", sim.time()}};
  summary["steps"] = sim.steps();
  summary["stopped_by"] = result.end == RunResult::End::stop_condition ? "stop condition"
                          : result.trip                                ? "watchdog"
                                                                       : "end time";
  summary["terms"] = terms_json(scene);
  summary["watchdog"] = watchdog_json(result, last_good);
  summary["settings"] = nlohmann::json::parse(scene.canonical_json);
  return summary;
}

// The wall's design estimate (observers/wall_load_estimate.h) with the measured forces as ratios to it.
void print_design_estimate(const nlohmann::json& summary, const std::string& wall) {
  const nlohmann::json* e = nullptr;
  if (summary.contains("analysis") && summary["analysis"].contains("wall_design_estimates") &&
      summary["analysis"]["wall_design_estimates"].contains(wall)) {
    e = &summary["analysis"]["wall_design_estimates"][wall];
  }
  if (e == nullptr || e->is_null()) return;
  const auto ratio = [&](const char* key) {
    return e->contains(key) && (*e)[key].is_number() ? format_double((*e)[key].get<double>(), "%.3g") : std::string("-");
  };
  std::printf("wall %s: design estimate F = alpha rho v^2 h = %.3g N/m at t = %s s from the dense core 15 m upstream "
              "(v = %.3g m/s, h = %.3g m, rho = %.4g kg/m^3, c = %.3g); peak / F = %s, mean after impact / F = %s\n",
              wall.c_str(), (*e)["design_force_N_per_m"].get<double>(), format_double((*e)["time"].get<double>()).c_str(),
              (*e)["upstream_velocity_m_per_s"].get<double>(), (*e)["upstream_depth_m"].get<double>(),
              (*e)["bulk_density_kg_per_m3"].get<double>(), (*e)["solid_fraction"].get<double>(),
              ratio("peak_to_design").c_str(), ratio("mean_after_impact_to_design").c_str());
}

void print_result(const RunRequest& req, const Simulation& sim, const RunResult& result, const nlohmann::json& summary) {
  const double wall = result.wall_seconds;
  const double simulated = static_cast<double>(result.steps) * sim.terms().dt;
  std::printf("%s: %lld steps to t = %s s, %zu particles (%lld removed), %.2f s wall, %.3g M particle-steps/s, "
              "%.3g x real time -> %s\n",
              req.scene().name.c_str(), static_cast<long long>(result.steps), format_double(sim.time()).c_str(),
              sim.state().size(), static_cast<long long>(sim.removed()), wall,
              wall > 0 ? result.particle_steps / wall / 1e6 : 0.0, wall > 0 ? simulated / wall : 0.0,
              req.out_dir.string().c_str());
  if (summary.contains("energy")) {
    const nlohmann::json& e = summary["energy"];
    std::printf("energy residual %.2g %% of the work done (%.3g of %.3g J/m; dissipated %.3g J/m)\n",
                100.0 * e["residual_fraction"].get<double>(), e["residual_J_per_m"].get<double>(),
                e["work_done_J_per_m"].get<double>(), e["dissipated_J_per_m"].get<double>());
  }
  if (summary.contains("analysis") && summary["analysis"].contains("deposit")) {
    const nlohmann::json& d = summary["analysis"]["deposit"];
    std::printf("deposit at t = %s s: length %.1f m (middle 95 %%: %.1f m), max thickness %.1f m, %d disks, %d still "
                "behind the plain (paper at 18 s: %.1f m, %.1f m)%s\n",
                format_double(d["time"].get<double>()).c_str(), d["length_m"].get<double>(),
                d["central_length_m"].get<double>(), d["max_thickness_m"].get<double>(), d["count"].get<int>(),
                d["behind_plain"].get<int>(), d["paper_length_m"].get<double>(), d["paper_max_thickness_m"].get<double>(),
                d["settled"].get<bool>() ? "" : "; the head is still moving");
    if (d.contains("at_rest")) {
      const nlohmann::json& r = d["at_rest"];
      std::printf("at rest on the plain (slower than %s m/s): %.0f %% of the disks, %.1f m long, %.1f m thick (the "
                  "paper's deposit: all of them)\n",
                  format_double(r["rest_speed_m_per_s"].get<double>()).c_str(), 100.0 * r["fraction"].get<double>(),
                  r["length_m"].get<double>(), r["max_thickness_m"].get<double>());
    }
  }
  const nlohmann::json walls = summary.contains("walls") ? summary.at("walls") : nlohmann::json::object();
  for (auto it = walls.begin(); it != walls.end(); ++it) {
    const nlohmann::json& w = it.value();
    std::printf("wall %s: first impact at %s s, peak normal force %.3g N/m, mean after impact %.3g N/m, peak base "
                "moment %.3g N m/m, run-up %.1f m\n",
                it.key().c_str(), format_double(w["impact_time"].get<double>()).c_str(), w["peak_normal_force_N_per_m"].get<double>(),
                w["mean_normal_force_after_impact_N_per_m"].get<double>(), w["peak_moment_Nm_per_m"].get<double>(),
                w["max_runup_m"].get<double>());
    print_design_estimate(summary, it.key());
  }
}

// The paper's figures from the CSVs just written (gnuplot); a missing gnuplot costs the plots, not the run.
void make_plots(const RunRequest& req) {
  try {
    const std::vector<PlotResult> plots = plot_run(req.out_dir.string());
    if (!req.quiet && !plots.empty()) std::cerr << plots.size() << " plots in " << (req.out_dir / "plots").string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "warning: no plots: " << e.what() << "\n";
  }
}

// The run's page (app/report/run_report.h), after its plots; a failure costs the page, not the run.
void make_report(const RunRequest& req) {
  try {
    const fs::path page = write_run_report(req.out_dir);
    if (!req.quiet) std::printf("report: %s\n", page.string().c_str());
  } catch (const std::exception& e) {
    std::cerr << "warning: no report: " << e.what() << "\n";
  }
}

// A run stopped by SIGINT/SIGTERM: its rolling checkpoint says where to continue.
int report_interrupted(const RunRequest& req, const RunLoop& loop, const RunResult& result, const Simulation& sim) {
  const fs::path ckpt = CheckpointPolicy::rolling_file(loop.checkpoints().dir());
  std::cerr << req.scene().file << ": interrupted by " << (result.signal == SIGINT ? "SIGINT" : "SIGTERM")
            << " at t = " << format_double(sim.time()) << " s; the outputs so far and the checkpoint " << ckpt.string()
            << " are written; continue with: debrisbox " << req.scene().file << " --resume auto"
            << (req.top ? " -o " + req.out_dir.string() : std::string()) << "\n";
  return 128 + result.signal;
}

// The end of a run: final files, final checkpoint (or last_good on a trip), then summary.json, written last.
int finish_run(const RunRequest& req, RunLoop& loop, const RunResult& result, const Simulation& sim) {
  const fs::path checkpoints = loop.checkpoints().dir();
  const fs::path last_good = result.trip && loop.last_good() ? checkpoints / "last_good.ckpt" : fs::path();
  nlohmann::json summary = summary_json(req, sim, result, last_good);
  summary["particles"]["departures"] = departures_json(loop.departures());
  nlohmann::json process = process_json(req, result, sim);
  loop.finish(summary, process);
  summary["process"] = process;
  if (!result.trip) {
    const Checkpoint final_state = loop.capture();
    write_checkpoint(checkpoints / "final.ckpt", final_state);
    if (!req.final_copy.empty()) write_checkpoint(req.final_copy, final_state);
    std::error_code ec;
    fs::remove(CheckpointPolicy::rolling_file(checkpoints), ec);  // superseded by final.ckpt
  } else if (loop.last_good()) {
    write_checkpoint(last_good, *loop.last_good());
  }
  write_file_atomically(req.out_dir / "summary.json", summary.dump(2) + "\n");
  if (req.top && req.render && !result.trip) make_plots(req);
  if (result.trip) {
    std::cerr << req.scene().file << ": " << result.trip->message << "\n";
    if (loop.last_good()) {
      std::cerr << "last good state (t = " << format_double(loop.last_good()->time()) << " s): " << last_good.string() << "\n";
    }
    return kExitWatchdog;
  }
  if (req.top && !req.quiet) print_result(req, sim, result, summary);
  if (req.top && req.render && req.scene().output.frames) make_report(req);
  return kExitDone;
}

// A run resumed into another folder than its checkpoint's takes along the scheduled checkpoints before the
// resume point (it cannot write them again), so that the folder holds what the uninterrupted run's does.
void copy_earlier_checkpoints(const RunRequest& req) {
  std::error_code ec;
  if (!req.resume || fs::equivalent(req.resume->run_dir, req.out_dir, ec)) return;
  const Checkpoint& c = req.resume->checkpoint;
  for (double t : req.scene().output.checkpoints) {
    if (std::llround((t - c.time_origin) / c.dt) > c.steps) continue;
    const fs::path name = fs::path("checkpoints") / checkpoint_file_name(t);
    if (!fs::exists(req.resume->run_dir / name, ec)) continue;
    write_file_atomically(req.out_dir / name, read_file(req.resume->run_dir / name));
  }
}

void report_leftovers(const std::vector<std::string>& removed, const fs::path& dir, bool quiet) {
  if (removed.empty() || quiet) return;
  std::cerr << "removed what an interrupted run left in " << dir.string() << ":";
  for (const std::string& f : removed) std::cerr << " " << f;
  std::cerr << "\n";
}

int run_one(const RunRequest& request) {
  RunRequest req = request;
  OutputFolder folder(req.out_dir, !req.top, req.quiet);
  if (!req.top) {
    // Another process may have made this prerequisite while we waited for its folder; or a killed run of it
    // left a checkpoint to continue from.
    if (cached_state(req.final_copy, req.hash())) return kExitDone;
    if (std::optional<ResumeChoice> c = newest_checkpoint(req.out_dir, req.hash(), req.end)) {
      if (!req.quiet) std::cerr << "continuing it from " << c->file.string() << " (t = " << format_double(c->checkpoint.time()) << " s)\n";
      req.resume = std::move(c);
    }
  }
  report_leftovers(folder.clear_leftovers(!req.resume), req.out_dir, req.quiet);
  copy_earlier_checkpoints(req);
  int status = kExitDone;
  std::optional<StartState> start = start_state(req, status);
  if (!start) return status;
  const Scene& scene = req.scene();
  std::unique_ptr<Simulation> sim = started_simulation(scene, std::move(*start));
  const std::int64_t end_steps = std::llround((req.end - sim->time_origin()) / scene.time.dt);
  RunLoop loop(*sim, scene, req.hash(), scene_domain(scene, req.plan->root_state), req.plan->limits[req.index].critical,
               end_steps, req.out_dir, req.checkpoint_every);
  add_observers(loop, req, *sim);
  if (req.resume) loop.restore(req.resume->checkpoint, req.resume->file.string());
  const RunResult result = loop.run(!req.resume);
  if (result.end == RunResult::End::interrupted) return report_interrupted(req, loop, result, *sim);
  return finish_run(req, loop, result, *sim);
}

// The run's request from the command line; SceneError for bad options.
RunRequest top_request(const RunOptions& options, const ScenePlan& plan) {
  const Scene& scene = plan.scene();
  RunRequest req;
  req.plan = &plan;
  req.index = plan.chain.size() - 1;
  req.out_dir = options.output_dir.empty() ? fs::path("out") / scene.name : fs::path(options.output_dir);
  req.cache_dir = options.cache_dir.empty() ? fs::path("out") / ".cache" : fs::path(options.cache_dir);
  req.end = scene.time.end;
  req.quiet = options.quiet;
  req.render = !options.no_render;
  req.checkpoint_every = scene.output.checkpoint_every;
  for (const Override& o : options.overrides) req.sets.push_back(override_text(o));
  const double start = scene.start ? scene.start->at : 0.0;
  if (options.until) {
    if (!(*options.until > start)) {
      throw SceneError(options.scene_file, "--until", "a time after the start (" + format_double(start) + " s)",
                       format_double(*options.until) + " s");
    }
    req.end = *options.until;
  }
  if (!options.resume.empty()) req.resume = choose_resume(options.resume, req.out_dir, plan.hash(), req.end, req.quiet);
  return req;
}

}  // namespace

std::optional<SceneStart> scene_start(const ScenePlan& plan, const std::string& cache_dir, bool quiet, int& status) {
  RunRequest req;
  req.plan = &plan;
  req.index = plan.chain.size() - 1;
  req.cache_dir = cache_dir.empty() ? fs::path("out") / ".cache" : fs::path(cache_dir);
  req.end = plan.scene().time.end;
  req.quiet = quiet;
  req.top = true;
  req.render = false;
  req.checkpoint_every = plan.scene().output.checkpoint_every;
  std::optional<StartState> s = start_state(req, status);
  if (!s) return std::nullopt;
  return SceneStart{std::move(s->particles), s->time_origin};
}

int run_command(const RunOptions& options) {
  ScenePlan plan;
  RunRequest req;
  try {
    plan = plan_scene(options.scene_file, options.overrides);
    req = top_request(options, plan);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const InterruptGuard interrupts;
  try {
    return run_one(req);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    // E.g. a full disk: every file written before is complete (writes are atomic), and so is the newest
    // checkpoint, from which the run can go on once the cause is removed.
    std::cerr << "error: " << e.what() << "\n";
    if (const auto c = newest_checkpoint(req.out_dir, plan.hash(), req.end)) {
      std::cerr << "the outputs written before are complete; once that is fixed, continue from " << c->file.string()
                << " (t = " << format_double(c->checkpoint.time()) << " s) with: debrisbox " << options.scene_file
                << " --resume auto" << (options.output_dir.empty() ? "" : " -o " + options.output_dir) << "\n";
    }
    return kExitFailure;
  }
}

}  // namespace debrisbox
