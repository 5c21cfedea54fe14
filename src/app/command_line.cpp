#include "app/command_line.h"

#include <iostream>

#include "app/chain/chain_overrides.h"
#include "app/check/check_scene.h"
#include "app/export/export_lammps_command.h"
#include "app/report/compare_runs.h"
#include "app/report/run_report.h"
#include "app/shared_options.h"
#include "common/scene_error.h"
#include "version.h"

namespace debrisbox {

namespace {

constexpr const char* kProgramDescription =
    "debrisbox: distinct element simulation of debris flows and dry rock avalanches";

std::vector<Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const std::string& s : sets) out.push_back(parse_chain_override(s));
  return out;
}

void declare_scene_run(CLI::App& command, CommandLineValues& v) {
  RunOptions& o = v.run;
  command.add_option("scene", o.scene_file, "scene file (JSON) to run")->check(CLI::ExistingFile);
  add_output_option(command, o.output_dir, "output folder", "out/<scene name>/");
  add_overrides_option(command, v.run_sets);
  command.add_option("--until", o.until, "stop at this simulated time (s) instead of /time/end");
  command.add_option("--resume", o.resume,
                     "continue this scene: from a checkpoint FILE, from the newest valid checkpoint of a run folder "
                     "DIR, or 'auto' (of the output folder)");
  add_cache_option(command, o.cache_dir);
  add_quiet_option(command, o.quiet);
  add_no_render_option(command, o.no_render, "skip frames, video and plots");
}

int run_scene(CommandLineValues& v) {
  v.run.overrides = parse_overrides(v.run_sets);
  return run_command(v.run);
}

void declare_check(CLI::App& command, CommandLineValues& v) {
  CheckValues& o = v.check;
  command.add_option("scene", o.scene_file, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  add_overrides_option(command, o.sets);
  command.add_option("--verify", o.verify_dir,
                     "folder of a `debrisbox verify` result whose advice to print (default out/verify/)");
}

int run_check(CommandLineValues& v) {
  return check_command(v.check.scene_file, parse_overrides(v.check.sets), v.check.verify_dir);
}

void declare_bench(CLI::App& command, CommandLineValues& v) {
  BenchOptions& o = v.bench;
  command.add_option("--sizes", o.sizes, "particle counts (default 1000 10000 100000)");
  command.add_option("--seconds", o.min_seconds, "minimum measured wall time per case (s)");
  command.add_option("--steps", o.steps,
                     "measure exactly this many steps per case (for callgrind; with --vs-lammps: instead of 1e7 "
                     "particle-steps per case)");
  command.add_option("--csv", o.csv, "also write the results to this CSV file");
  command.add_option("--case", o.cases,
                     "cases to run: collapse, pile (default both), frames (the cost of a frame at four sizes); with "
                     "--vs-lammps: flow, pile (default both)");
  command.add_flag("--vs-lammps", o.vs_lammps,
                   "time the same exported scenes in debrisbox and LAMMPS (lmp, mpirun on PATH), interleaved");
  command.add_option("--repetitions", o.repetitions, "with --vs-lammps: runs of each program per case (median)");
  command.add_option("--scheme", o.scheme, "velocity scheme of the measured cases: semi_implicit (default) or lagged");
}

int run_bench(CommandLineValues& v) { return bench_command(v.bench); }

void declare_compare(CLI::App& command, CommandLineValues& v) {
  CompareValues& o = v.compare;
  command.add_option("run_a", o.run_a, "output folder of the first run")->required()->check(CLI::ExistingDirectory);
  command.add_option("run_b", o.run_b, "output folder of the second run")->required()->check(CLI::ExistingDirectory);
  command.add_option("--every", o.every, "interval of the velocity table (s)");
}

int run_compare(CommandLineValues& v) { return compare_command(v.compare.run_a, v.compare.run_b, v.compare.every); }

void declare_report(CLI::App& command, CommandLineValues& v) {
  command.add_option("run", v.report_dir, "output folder of a finished run")->required()->check(CLI::ExistingDirectory);
}

int run_report(CommandLineValues& v) { return report_command(v.report_dir); }

void declare_export(CLI::App& command, CommandLineValues& v) {
  ExportValues& o = v.export_state;
  command.add_option("format", o.options.format, "csv (a run's state) or lammps (a scene's data file and input deck)")
      ->required()
      ->check(CLI::IsMember({"csv", "lammps"}));
  command.add_option("source", o.options.source,
                     "csv: a run folder (its checkpoints/final.ckpt) or a checkpoint file; lammps: a scene file")
      ->required()
      ->check(CLI::ExistingPath);
  add_output_option(command, o.options.output, "file (csv) or folder (lammps) to write",
                    "csv: RUN/state.csv, or the checkpoint's path with .csv; lammps: out/<scene name>/lammps");
  add_overrides_option(command, o.sets, "lammps");
  add_cache_option(command, o.cache_dir, "lammps");
}

int run_export(CommandLineValues& v) {
  const ExportValues& o = v.export_state;
  if (o.options.format == "lammps") {
    return export_lammps_command({o.options.source, parse_overrides(o.sets), o.options.output, o.cache_dir});
  }
  return export_command(o.options);
}

void declare_render(CLI::App& command, CommandLineValues& v) {
  RenderOptions& o = v.render;
  command.add_option("run", o.run_dir, "output folder of a run with frames")->required()->check(CLI::ExistingDirectory);
  add_output_option(command, o.output_dir, "folder for the frames and video", "RUN/render");
  command.add_option("--colour", o.colour, "radius or speed");
  command.add_option("--view", o.view, "front or domain");
  command.add_option("--front-width", o.front_width, "metres across a front close-up");
  command.add_option("--rotation", o.rotation, "degrees to turn the scene before drawing");
  command.add_option("--fps", o.fps, "frames per second of the video");
  command.add_option("--width", o.width, "pixels (even)");
  command.add_option("--height", o.height, "pixels (even)");
  command.add_flag("--vectors", o.velocity_vectors, "draw velocity vectors");
  command.add_flag("--forces", o.force_vectors, "draw wall-element force vectors");
}

int run_render(CommandLineValues& v) { return render_command(v.render); }

// Sweep's --set is not an override but a list of values for one (app/sweep/sweep_grid.h), so it is its own.
void declare_sweep(CLI::App& command, CommandLineValues& v) {
  SweepOptions& o = v.sweep;
  command.add_option("scene", o.scene_file, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  command.add_option("--set", o.sets,
                     "[SCENE:]/json/pointer=v1,v2,...: the values to try (repeatable; every combination runs; commas "
                     "inside [...], {...} and \"...\" belong to a value)");
  command.add_option("--seeds", o.seeds, "runs per grid point, the chain root's generator seed at base, base + 1, ...");
  add_jobs_option(command, o.jobs);
  add_output_option(command, o.output_dir, "sweep folder", "out/<scene name>-sweep/");
  add_cache_option(command, o.cache_dir);
  add_quiet_option(command, o.quiet);
  add_no_render_option(command, o.no_plots, "no plots (sweep.csv only)");
  command.add_flag("--zip", o.zip, "run the k-th values of every --set list together (lists of one length), not every combination");
  command.add_flag("--resume", o.resume,
                   "keep the runs an earlier sweep of the same grid into the folder finished, run the others");
}

int run_sweep(CommandLineValues& v) { return sweep_command(v.sweep); }

void declare_verify(CLI::App& command, CommandLineValues& v) {
  VerifyOptions& o = v.verify;
  command.add_flag("--quick", o.quick, "the analytic part and a reduced scene part (a small flow), under two minutes");
  add_output_option(command, o.output_dir, "verify folder", "out/verify/");
  command.add_option("--seeds", o.seeds, "generator seeds and perturbations per scene (default 4 quick, 16 full)");
  add_jobs_option(command, o.jobs);
  add_cache_option(command, o.cache_dir);
  add_quiet_option(command, o.quiet, "no progress lines and no report");
}

int run_verify(CommandLineValues& v) { return verify_command(v.verify); }

void declare_calibrate(CLI::App& command, CommandLineValues& v) {
  CalibrateOptions& o = v.calibrate;
  command.add_option("spec", o.spec_file, "calibration spec (JSON): scenes, parameters, targets, seeds, search")
      ->required()
      ->check(CLI::ExistingFile);
  add_output_option(command, o.output_dir, "campaign folder", "out/<spec name>-calibrate/");
  add_jobs_option(command, o.jobs);
  command.add_flag("--resume", o.resume, "continue the campaign in the folder where it stopped");
  add_cache_option(command, o.cache_dir);
  add_quiet_option(command, o.quiet);
  add_no_render_option(command, o.no_plots, "no plots (points.csv, best.json and best/ only)");
}

int run_calibrate(CommandLineValues& v) { return calibrate_command(v.calibrate); }

constexpr Command kRunScene{"", "run a scene: debrisbox SCENE.json [OPTIONS]", declare_scene_run, run_scene};

constexpr Command kSubcommands[] = {
    {"check", "validate a scene and print what will be simulated", declare_check, run_check},
    {"bench", "measure particle-steps per second on standard cases", declare_bench, run_bench},
    {"compare", "two finished runs side by side (e.g. dry vs wet)", declare_compare, run_compare},
    {"report", "write RUN/report.html: one page of a finished run, for reading offline", declare_report, run_report},
    {"export", "write a run's state as a file another scene reads (csv), or a scene as a LAMMPS deck (lammps)",
     declare_export, run_export},
    {"render", "draw a finished run's frames again, without simulating", declare_render, run_render},
    {"sweep", "run a scene over a grid of --set values (and seeds) and tabulate the results", declare_sweep, run_sweep},
    {"verify", "how far the results can be trusted: seeds, perturbations, dt and Kn", declare_verify, run_verify},
    {"calibrate", "search a spec's parameters for the values that meet its targets, over seeds", declare_calibrate,
     run_calibrate},
};

}  // namespace

const Command& run_scene_command() { return kRunScene; }

std::span<const Command> subcommands() { return kSubcommands; }

void declare_command_line(CLI::App& app, CommandLineValues& values) {
  app.description(kProgramDescription);
  app.set_version_flag("--version", std::string("debrisbox ") + kVersion);
  app.require_subcommand(0, 1);
  kRunScene.declare(app, values);
  for (const Command& c : kSubcommands) c.declare(*app.add_subcommand(c.name, c.description), values);
}

std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv) {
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
  return std::nullopt;
}

const Command& chosen_command(const CLI::App& app) {
  for (const Command& c : kSubcommands) {
    if (app.got_subcommand(c.name)) return c;
  }
  return kRunScene;
}

int run_command_line(const CLI::App& app, CommandLineValues& values) {
  const Command& command = chosen_command(app);
  if (&command == &kRunScene && values.run.scene_file.empty()) {
    std::cerr << app.help();
    return kExitBadInput;
  }
  try {
    return command.run(values);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace debrisbox
