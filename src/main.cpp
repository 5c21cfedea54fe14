// debrisbox: Distinct Element simulation of debris flows and dry rock avalanches on top of Box2D.
// CLI11 fills the options; one call runs each command.
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/bench/bench.h"
#include "app/chain/chain_overrides.h"
#include "app/check/check_scene.h"
#include "app/export/export_command.h"
#include "app/export/export_lammps_command.h"
#include "app/render/render_run.h"
#include "app/report/compare_runs.h"
#include "app/report/run_report.h"
#include "app/run/run_scene.h"
#include "app/sweep/sweep_command.h"
#include "app/verify/verify_command.h"
#include "common/scene_error.h"
#include "version.h"

using namespace debrisbox;

namespace {

std::vector<Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const std::string& s : sets) out.push_back(parse_chain_override(s));
  return out;
}

// The options of each command, filled by CLI11.
struct Commands {
  RunOptions run;
  std::vector<std::string> sets;
  CLI::App* check = nullptr;
  std::string check_file;
  std::vector<std::string> check_sets;
  std::string check_verify;
  CLI::App* bench = nullptr;
  BenchOptions bench_options;
  CLI::App* compare = nullptr;
  std::string run_a, run_b;
  double compare_every = 2.0;
  CLI::App* report = nullptr;
  std::string report_dir;
  CLI::App* export_state = nullptr;
  ExportOptions export_options;
  std::vector<std::string> export_sets;
  std::string export_cache;
  CLI::App* render = nullptr;
  RenderOptions render_options;
  CLI::App* sweep = nullptr;
  SweepOptions sweep_options;
  CLI::Option* sweep_jobs = nullptr;
  int jobs = 0;
  CLI::App* verify = nullptr;
  VerifyOptions verify_options;
  CLI::Option* verify_seeds = nullptr;
  CLI::Option* verify_jobs = nullptr;
  int verify_seed_count = 0, verify_job_count = 0;
};

constexpr const char* kSetHelp =
    "override a scene value: /json/pointer=value, or SCENE:/json/pointer=value for the scene of the chain named "
    "SCENE (repeatable)";

void add_run_options(CLI::App& app, Commands& c) {
  app.add_option("scene", c.run.scene_file, "scene file (JSON) to run")->check(CLI::ExistingFile);
  app.add_option("-o,--output", c.run.output_dir, "output folder (default out/<scene name>/)");
  app.add_option("--set", c.sets, kSetHelp);
  app.add_option("--until", c.run.until, "stop at this simulated time (s) instead of /time/end");
  app.add_option("--resume", c.run.resume,
                 "continue this scene: from a checkpoint FILE, from the newest valid checkpoint of a run folder DIR, "
                 "or 'auto' (of the output folder)");
  app.add_option("--cache", c.run.cache_dir, "folder for cached prerequisite states (default out/.cache/)");
  app.add_flag("-q,--quiet", c.run.quiet, "no progress line and no closing line");
  app.add_flag("--no-render", c.run.no_render, "skip frames, video and plots");
}

void add_check_command(CLI::App& app, Commands& c) {
  c.check = app.add_subcommand("check", "validate a scene and print what will be simulated");
  c.check->add_option("scene", c.check_file, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  c.check->add_option("--set", c.check_sets, kSetHelp);
  c.check->add_option("--verify", c.check_verify,
                      "folder of a `debrisbox verify` result whose advice to print (default out/verify/)");
}

void add_bench_command(CLI::App& app, Commands& c) {
  c.bench = app.add_subcommand("bench", "measure particle-steps per second on standard cases");
  BenchOptions& o = c.bench_options;
  c.bench->add_option("--sizes", o.sizes, "particle counts (default 1000 10000 100000)");
  c.bench->add_option("--seconds", o.min_seconds, "minimum measured wall time per case (s)");
  c.bench->add_option("--steps", o.steps,
                      "measure exactly this many steps per case (for callgrind; with --vs-lammps: instead of 1e7 "
                      "particle-steps per case)");
  c.bench->add_option("--csv", o.csv, "also write the results to this CSV file");
  c.bench->add_option("--case", o.cases,
                      "cases to run: collapse, pile (default both), frames (the cost of a frame at four sizes); with "
                      "--vs-lammps: flow, pile (default both)");
  c.bench->add_flag("--vs-lammps", o.vs_lammps,
                    "time the same exported scenes in debrisbox and LAMMPS (lmp, mpirun on PATH), interleaved");
  c.bench->add_option("--repetitions", o.repetitions, "with --vs-lammps: runs of each program per case (median)");
}

void add_compare_command(CLI::App& app, Commands& c) {
  c.compare = app.add_subcommand("compare", "two finished runs side by side (e.g. dry vs wet)");
  c.compare->add_option("run_a", c.run_a, "output folder of the first run")->required()->check(CLI::ExistingDirectory);
  c.compare->add_option("run_b", c.run_b, "output folder of the second run")->required()->check(CLI::ExistingDirectory);
  c.compare->add_option("--every", c.compare_every, "interval of the velocity table (s)");
}

void add_report_command(CLI::App& app, Commands& c) {
  c.report = app.add_subcommand("report", "write RUN/report.html: one page of a finished run, for reading offline");
  c.report->add_option("run", c.report_dir, "output folder of a finished run")->required()->check(CLI::ExistingDirectory);
}

void add_export_command(CLI::App& app, Commands& c) {
  c.export_state = app.add_subcommand(
      "export", "write a run's state as a file another scene reads (csv), or a scene as a LAMMPS deck (lammps)");
  ExportOptions& o = c.export_options;
  c.export_state->add_option("format", o.format, "csv (a run's state) or lammps (a scene's data file and input deck)")
      ->required()
      ->check(CLI::IsMember({"csv", "lammps"}));
  c.export_state->add_option("source", o.source,
                             "csv: a run folder (its checkpoints/final.ckpt) or a checkpoint file; lammps: a scene file")
      ->required()
      ->check(CLI::ExistingPath);
  c.export_state->add_option("-o,--output", o.output,
                             "csv: file to write (default RUN/state.csv, or the checkpoint's path with .csv); lammps: "
                             "folder (default out/<scene name>/lammps)");
  c.export_state->add_option("--set", c.export_sets, std::string("lammps: ") + kSetHelp);
  c.export_state->add_option("--cache", c.export_cache, "lammps: where a chained scene's prerequisite states are kept");
}

void add_render_command(CLI::App& app, Commands& c) {
  c.render = app.add_subcommand("render", "draw a finished run's frames again, without simulating");
  RenderOptions& o = c.render_options;
  c.render->add_option("run", o.run_dir, "output folder of a run with frames")->required()->check(CLI::ExistingDirectory);
  c.render->add_option("-o,--output", o.output_dir, "folder for the frames and video (default RUN/render)");
  c.render->add_option("--colour", o.colour, "radius or speed");
  c.render->add_option("--view", o.view, "front or domain");
  c.render->add_option("--front-width", o.front_width, "metres across a front close-up");
  c.render->add_option("--rotation", o.rotation, "degrees to turn the scene before drawing");
  c.render->add_option("--fps", o.fps, "frames per second of the video");
  c.render->add_option("--width", o.width, "pixels (even)");
  c.render->add_option("--height", o.height, "pixels (even)");
  c.render->add_flag("--vectors", o.velocity_vectors, "draw velocity vectors");
  c.render->add_flag("--forces", o.force_vectors, "draw wall-element force vectors");
}

void add_sweep_command(CLI::App& app, Commands& c) {
  c.sweep = app.add_subcommand("sweep", "run a scene over a grid of --set values (and seeds) and tabulate the results");
  SweepOptions& o = c.sweep_options;
  c.sweep->add_option("scene", o.scene_file, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  c.sweep->add_option("--set", o.sets,
                      "[SCENE:]/json/pointer=v1,v2,...: the values to try (repeatable; every combination runs; commas "
                      "inside [...], {...} and \"...\" belong to a value)");
  c.sweep->add_option("--seeds", o.seeds, "runs per grid point, the chain root's generator seed at base, base + 1, ...");
  c.sweep_jobs = c.sweep->add_option("--jobs", c.jobs, "runs at once (default: one per core)");
  c.sweep->add_option("-o,--output", o.output_dir, "sweep folder (default out/<scene name>-sweep/)");
  c.sweep->add_option("--cache", o.cache_dir, "folder for cached prerequisite states (default out/.cache/)");
  c.sweep->add_flag("-q,--quiet", o.quiet, "no progress line and no closing line");
  c.sweep->add_flag("--no-render", o.no_plots, "no plots (sweep.csv only)");
}

void add_verify_command(CLI::App& app, Commands& c) {
  c.verify = app.add_subcommand("verify", "how far the results can be trusted: seeds, perturbations, dt and Kn");
  VerifyOptions& o = c.verify_options;
  c.verify->add_flag("--quick", o.quick, "the analytic part and a reduced scene part (a small flow), under two minutes");
  c.verify->add_option("-o,--output", o.output_dir, "verify folder (default out/verify/)");
  c.verify_seeds = c.verify->add_option("--seeds", c.verify_seed_count,
                                        "generator seeds and perturbations per scene (default 4 quick, 16 full)");
  c.verify_jobs = c.verify->add_option("--jobs", c.verify_job_count, "runs at once (default: one per core)");
  c.verify->add_option("--cache", o.cache_dir, "folder for cached prerequisite states (default out/.cache/)");
  c.verify->add_flag("-q,--quiet", o.quiet, "no progress lines and no report");
}

int dispatch(const CLI::App& app, Commands& c) {
  if (*c.check) return check_command(c.check_file, parse_overrides(c.check_sets), c.check_verify);
  if (*c.verify) {
    if (c.verify_seeds->count() > 0) c.verify_options.seeds = c.verify_seed_count;
    if (c.verify_jobs->count() > 0) c.verify_options.jobs = c.verify_job_count;
    return verify_command(c.verify_options);
  }
  if (*c.bench) return bench_command(c.bench_options);
  if (*c.compare) return compare_command(c.run_a, c.run_b, c.compare_every);
  if (*c.report) return report_command(c.report_dir);
  if (*c.export_state && c.export_options.format == "lammps") {
    return export_lammps_command({c.export_options.source, parse_overrides(c.export_sets), c.export_options.output,
                                  c.export_cache});
  }
  if (*c.export_state) return export_command(c.export_options);
  if (*c.render) return render_command(c.render_options);
  if (*c.sweep) {
    if (c.sweep_jobs->count() > 0) c.sweep_options.jobs = c.jobs;
    return sweep_command(c.sweep_options);
  }
  if (c.run.scene_file.empty()) {
    std::cerr << app.help();
    return kExitBadInput;
  }
  c.run.overrides = parse_overrides(c.sets);
  return run_command(c.run);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"debrisbox: distinct element simulation of debris flows and dry rock avalanches"};
  app.set_version_flag("--version", std::string("debrisbox ") + kVersion);
  app.require_subcommand(0, 1);
  Commands commands;
  add_run_options(app, commands);
  add_check_command(app, commands);
  add_bench_command(app, commands);
  add_compare_command(app, commands);
  add_report_command(app, commands);
  add_export_command(app, commands);
  add_render_command(app, commands);
  add_sweep_command(app, commands);
  add_verify_command(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  try {
    return dispatch(app, commands);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
