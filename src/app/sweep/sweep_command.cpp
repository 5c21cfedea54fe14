#include "app/sweep/sweep_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "app/chain/chain_overrides.h"
#include "app/chain/scene_plan.h"
#include "app/run/interrupt.h"
#include "app/run/output_folder.h"
#include "app/run/run_scene.h"
#include "app/sweep/sweep_grid.h"
#include "app/sweep/sweep_plots.h"
#include "app/sweep/sweep_progress.h"
#include "app/sweep/sweep_table.h"
#include "common/scene_error.h"
#include "io/atomic_file.h"
#include "process/child_process.h"
#include "process/program_path.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSeedPointer = "/particles/generator/seed";

// Everything a sweep needs, checked before any run starts.
struct SweepSetup {
  std::vector<SweepParameter> parameters;
  std::vector<SweepResult> results;              // one per run, in sweep order
  std::vector<std::vector<Override>> overrides;  // per run, the seed's included
  std::vector<std::string> comments;             // sweep.csv's '#' lines
  std::string scene_file, scene_name;
  fs::path dir, cache, exe;
  std::size_t jobs = 1;
  int seeds = 1;
  bool zip = false;
};

// The chain before any run: as its files say, else (a file valid only with the sweep's values) with the first
// grid point's values. `as_files` says which.
std::vector<Scene> preflight_chain(const std::string& file, const std::vector<SweepParameter>& parameters,
                                   bool& as_files) {
  as_files = true;
  try {
    return load_chain(file, {});
  } catch (const SceneError&) {
    std::vector<Override> first;
    for (const SweepParameter& p : parameters) first.push_back(p.at(0));
    as_files = false;
    return load_chain(file, first);
  }
}

void check_counts(const SweepOptions& o, const Scene& root) {
  if (o.seeds < 1) throw SceneError("", "--seeds", "a number of runs per grid point >= 1", std::to_string(o.seeds));
  if (o.jobs && *o.jobs < 1) throw SceneError("", "--jobs", "a number of runs at once >= 1", std::to_string(*o.jobs));
  if (o.seeds > 1 && !root.particles.generator) {
    throw SceneError(root.file, "/particles/generator", "a generator to seed (--seeds " + std::to_string(o.seeds) +
                                                            " varies the seed of the chain's root scene, " + root.name + ")",
                     "none: the scene lists its particles");
  }
}

// The root's generator seed with one grid point's values (the chain as the files say when they do not load).
std::optional<std::uint64_t> base_seed(const std::string& file, const std::vector<Override>& overrides,
                                       const Scene& preflight_root) {
  const Scene* root = &preflight_root;
  std::vector<Scene> chain;
  try {
    chain = load_chain(file, overrides);
    root = &chain.front();
  } catch (const SceneError&) {
    // The run says what is wrong with these values; its row keeps the seed the files give.
  }
  if (!root->particles.generator) return std::nullopt;
  return root->particles.generator->seed;
}

// Each run's row (folder, values, seed) and overrides.
void add_runs(SweepSetup& s, const std::vector<Scene>& chain) {
  const std::string root_prefix = chain.size() == 1 ? std::string() : chain_names(chain).back();
  std::map<std::size_t, std::optional<std::uint64_t>> seeds;  // per grid point
  for (const SweepRun& run : sweep_runs(s.parameters, s.seeds, s.zip)) {
    std::vector<Override> overrides = run_overrides(s.parameters, run);
    if (!seeds.count(run.point)) seeds[run.point] = base_seed(s.scene_file, overrides, chain.front());
    SweepResult r;
    r.run = run;
    if (const auto base = seeds[run.point]) r.seed = *base + static_cast<std::uint64_t>(run.seed_offset);
    if (s.seeds > 1 && r.seed) overrides.push_back(Override{kSeedPointer, std::to_string(*r.seed), root_prefix});
    s.results.push_back(std::move(r));
    s.overrides.push_back(std::move(overrides));
  }
}

std::string grid_text(const SweepSetup& s) {
  std::string grid;
  for (const SweepParameter& p : s.parameters) {
    if (p.values.size() < 2) continue;
    grid += (grid.empty() ? (s.zip ? "points of " : "grid ") : (s.zip ? " with " : " x ")) + p.label() + " (" +
            std::to_string(p.values.size()) + ")";
  }
  return (grid.empty() ? std::string("no values swept") : grid) + ", " + std::to_string(s.seeds) +
         (s.seeds == 1 ? " seed" : " seeds") + " per point, " + std::to_string(s.results.size()) + " runs";
}

std::vector<std::string> sweep_comments(const SweepSetup& s, const std::vector<Scene>& chain, bool as_files) {
  const std::string root = chain_names(chain).back();
  const std::string seed = (chain.size() == 1 ? std::string() : root + ":") + kSeedPointer;
  const std::string hash = chain_hashes(chain).back() + (as_files ? " as its files say" : " with the first values");
  return {
      std::string("debrisbox ") + kVersion + ", sweep of scene " + s.scene_name + " (" + s.scene_file + ", hash " +
          hash + "): " + grid_text(s),
      "each run: debrisbox " + s.scene_file + " -o " + (s.dir / "run-XXX").string() + " --cache " +
          s.cache.string() + " -q --no-render --set ... (its values below" +
          (s.seeds > 1 ? "; the seed as " + seed : std::string()) + ")",
      "columns: run (its folder here), one per --set (its value), seed (the generator seed of the chain's root "
      "scene " + root + "), exit_status (0 done, 1 failure, 2 bad input, 3 watchdog, 128 + a signal; empty: not "
      "run), wall_time_s (the run's process, prerequisites included), particle_steps_per_s (the scene asked for, "
      "from summary.json's process), the headline numbers of its summary.json (final.*, energy.*, analysis.*, "
      "walls.*, time.to, particles.removed), message (the first line of a failed run's error)"};
}

SweepSetup prepare_sweep(const SweepOptions& o) {
  SweepSetup s;
  s.parameters = parse_sweep_parameters(o.sets);
  s.scene_file = o.scene_file;
  s.seeds = o.seeds;
  s.zip = o.zip;
  bool as_files = true;
  const std::vector<Scene> chain = preflight_chain(o.scene_file, s.parameters, as_files);
  std::vector<Override> targets;
  for (const SweepParameter& p : s.parameters) targets.push_back(p.at(0));
  check_override_targets(targets, chain_names(chain), o.scene_file);
  check_counts(o, chain.front());
  s.scene_name = chain.back().name;
  s.dir = o.output_dir.empty() ? fs::path("out") / (s.scene_name + "-sweep") : fs::path(o.output_dir);
  s.cache = o.cache_dir.empty() ? fs::path("out") / ".cache" : fs::path(o.cache_dir);
  s.jobs = o.jobs ? static_cast<std::size_t>(*o.jobs) : std::max(1u, std::thread::hardware_concurrency());
  s.exe = own_executable();
  add_runs(s, chain);
  s.comments = sweep_comments(s, chain, as_files);
  return s;
}

// A run going: its process, which run, since when, and the temporary file its output goes to.
struct Running {
  ChildProcess child;
  std::size_t index = 0;
  std::chrono::steady_clock::time_point start;
  fs::path output;
};

fs::path run_dir(const SweepSetup& s, std::size_t k) { return s.dir / s.results[k].run.folder; }

std::vector<std::string> run_arguments(const SweepSetup& s, std::size_t k) {
  std::vector<std::string> args{s.scene_file, "-o", run_dir(s, k).string(), "--cache", s.cache.string(), "-q",
                                "--no-render"};
  for (const Override& o : s.overrides[k]) {
    args.push_back("--set");
    args.push_back(override_text(o));
  }
  return args;
}

void launch(const SweepSetup& s, std::size_t k, std::vector<Running>& running) {
  const fs::path dir = run_dir(s, k);
  fs::create_directories(dir);
  std::error_code ec;
  fs::remove(dir / "summary.json", ec);  // an earlier sweep's: a row reads only the summary its own run wrote
  // Named as every temporary file (`.NAME.tmp.PID`), so that a run into the folder clears it once we are gone.
  const fs::path output = dir / (".log.txt.tmp." + std::to_string(::getpid()));
  running.push_back(Running{spawn(s.exe, run_arguments(s, k), background_job(output)), k,
                            std::chrono::steady_clock::now(), output});
}

// The first run (in start order) that has ended, when one has; it does not wait.
std::vector<Running>::iterator ended_run(std::vector<Running>& running) {
  return std::find_if(running.begin(), running.end(), [](Running& r) { return r.child.try_wait().has_value(); });
}

// A finished run's summary.json into its row.
void read_summary(const SweepSetup& s, std::size_t k, SweepResult& row) {
  try {
    const nlohmann::json summary = nlohmann::json::parse(read_file(run_dir(s, k) / "summary.json"));
    row.headlines = headline_numbers(summary);
    const nlohmann::json* rate = summary.contains("process") ? &summary["process"] : nullptr;
    if (rate && rate->contains("particle_steps_per_s")) row.particle_steps_per_s = (*rate)["particle_steps_per_s"].get<double>();
  } catch (const std::exception& e) {
    row.message = std::string("exit status 0 but no readable summary.json: ") + e.what();
  }
}

// A run has ended: its output becomes log.txt (atomically), its summary.json its row.
void collect(SweepSetup& s, const Running& r, int status) {
  SweepResult& row = s.results[r.index];
  row.status = status;
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
  std::string output;
  std::error_code ec;
  if (fs::exists(r.output, ec)) output = read_file(r.output);
  write_file_atomically(run_dir(s, r.index) / "log.txt", output);
  fs::remove(r.output, ec);
  if (status != 0) {
    row.message = first_error_line(output);
    if (row.message.empty()) row.message = "exit status " + std::to_string(status) + " without a message";
    return;
  }
  read_summary(s, r.index, row);
}

// --resume: the runs of DIR/sweep.csv that finished (with their summary.json there), when its '#' lines are this
// sweep's (the same program, scene, hash, grid and run command), as run index -> wall time; none otherwise.
std::map<std::size_t, double> finished_before(const SweepSetup& s) {
  std::map<std::size_t, double> finished;
  std::error_code ec;
  if (!fs::exists(s.dir / "sweep.csv", ec)) return finished;
  SweepCsvRead before;
  try {
    before = read_sweep_csv(s.dir / "sweep.csv");
  } catch (const std::exception&) {
    return finished;  // not a sweep.csv this program wrote: every run runs
  }
  if (before.comments != s.comments) return finished;
  for (const SweepRowRead& row : before.rows) {
    for (std::size_t k = 0; k < s.results.size(); ++k) {
      if (s.results[k].run.folder == row.run && row.done() && fs::exists(run_dir(s, k) / "summary.json", ec)) {
        finished[k] = row.wall_s;
      }
    }
  }
  return finished;
}

// --resume: the finished runs read back as their run would have been collected; returns how many.
std::size_t keep_finished(SweepSetup& s) {
  const std::map<std::size_t, double> finished = finished_before(s);
  for (const auto& [k, wall] : finished) {
    SweepResult& row = s.results[k];
    row.status = 0;
    row.wall_s = wall;
    read_summary(s, k, row);
  }
  return finished.size();
}

void write_table(const SweepSetup& s) {
  write_file_atomically(s.dir / "sweep.csv", sweep_csv(s.comments, s.parameters, s.results));
}

// Runs every run, s.jobs at once; returns the signal that stopped the sweep, or 0. A signal is passed on once to
// the runs going (each writes its checkpoint), and no run starts after it.
int run_all(SweepSetup& s, SweepProgress& progress) {
  std::vector<Running> running;
  std::size_t next = 0;
  bool passed_on = false;
  while (true) {
    const int stop_signal = interrupt_signal();
    if (stop_signal && !passed_on) {
      for (Running& r : running) r.child.send_signal(stop_signal);
      passed_on = true;
    }
    while (!stop_signal && running.size() < s.jobs && next < s.results.size()) {
      if (s.results[next].status) {
        ++next;  // finished in an earlier sweep (--resume)
        continue;
      }
      launch(s, next++, running);
    }
    if (running.empty()) return stop_signal;
    if (const auto ended = ended_run(running); ended != running.end()) {
      const int status = ended->child.status()->shell_code();
      collect(s, *ended, status);
      const SweepResult& row = s.results[ended->index];
      running.erase(ended);
      write_table(s);
      progress.finished(row.run.folder, status, !row.done(), running.size());
      continue;
    }
    progress.tick(running.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::size_t plot_results(const SweepSetup& s) {
  try {
    return plot_sweep(s.dir / "plots", s.scene_name, s.parameters, s.results, s.seeds).size();
  } catch (const std::exception& e) {
    std::cerr << "warning: no plots: " << e.what() << "\n";
    return 0;
  }
}

void print_closing(const SweepSetup& s, std::size_t plots, double wall) {
  std::size_t failed = 0;
  std::string which;
  for (const SweepResult& r : s.results) {
    if (r.done() || !r.status) continue;
    if (++failed <= 3) which += std::string(failed > 1 ? ", " : " (") + r.run.folder + ": exit " + std::to_string(*r.status);
  }
  if (failed > 3) which += ", ...";
  if (failed > 0) which += ")";
  std::printf("sweep of %s: %zu runs in %s, %zu failed%s -> %s", s.scene_name.c_str(), s.results.size(),
              format_duration(wall).c_str(), failed, which.c_str(), (s.dir / "sweep.csv").string().c_str());
  if (plots > 0) std::printf(", %zu plots in %s", plots, (s.dir / "plots").string().c_str());
  std::printf("\n");
}

int finish_sweep(SweepSetup& s, const SweepOptions& o, int stop_signal, double wall) {
  for (SweepResult& r : s.results) {
    if (!r.status) r.message = std::string("not run: the sweep was stopped by ") + (stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
  }
  write_table(s);
  const std::size_t plots = stop_signal || o.no_plots ? 0 : plot_results(s);
  if (!o.quiet) print_closing(s, plots, wall);
  if (stop_signal) return 128 + stop_signal;
  for (const SweepResult& r : s.results) {
    if (!r.done()) return kExitFailure;
  }
  return kExitDone;
}

}  // namespace

int sweep_command(const SweepOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SweepSetup s;
  std::unique_ptr<OutputFolder> folder;
  try {
    s = prepare_sweep(options);
    folder = std::make_unique<OutputFolder>(s.dir, false, options.quiet);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  folder->clear_leftovers(false);
  const std::size_t kept = options.resume ? keep_finished(s) : 0;
  write_table(s);
  const InterruptGuard interrupts;
  SweepProgress progress(s.results.size() - kept, !options.quiet);
  const int stop_signal = run_all(s, progress);
  progress.close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return finish_sweep(s, options, stop_signal, wall);
}

}  // namespace debrisbox
