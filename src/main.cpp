// debrisbox: Distinct Element simulation of debris flows and dry rock avalanches on top of Box2D.
// CLI11 fills the options; one call runs each command.
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/bench.h"
#include "app/check_scene.h"
#include "app/compare_runs.h"
#include "app/render_run.h"
#include "app/run_scene.h"
#include "scene/scene_error.h"
#include "version.h"

using namespace debrisbox;

namespace {

std::vector<Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const std::string& s : sets) out.push_back(parse_override(s));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"debrisbox: distinct element simulation of debris flows and dry rock avalanches"};
  app.set_version_flag("--version", std::string("debrisbox ") + kVersion);
  app.require_subcommand(0, 1);

  RunOptions run;
  std::vector<std::string> sets;
  app.add_option("scene", run.scene_file, "scene file (JSON) to run")->check(CLI::ExistingFile);
  app.add_option("-o,--output", run.output_dir, "output folder (default out/<scene name>/)");
  app.add_option("--set", sets, "override a scene value: /json/pointer=value (repeatable)");
  app.add_option("--until", run.until, "stop at this simulated time (s) instead of /time/end");
  app.add_option("--resume", run.resume,
                 "continue this scene: from a checkpoint FILE, from the newest valid checkpoint of a run folder DIR, "
                 "or 'auto' (of the output folder)");
  app.add_option("--cache", run.cache_dir, "folder for cached prerequisite states (default out/.cache/)");
  app.add_flag("-q,--quiet", run.quiet, "no progress line and no closing line");
  app.add_flag("--no-render", run.no_render, "skip frames, video and plots");

  CLI::App* check = app.add_subcommand("check", "validate a scene and print what will be simulated");
  std::string check_file;
  std::vector<std::string> check_sets;
  check->add_option("scene", check_file, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  check->add_option("--set", check_sets, "override a scene value: /json/pointer=value (repeatable)");

  CLI::App* bench = app.add_subcommand("bench", "measure particle-steps per second on standard cases");
  BenchOptions bench_options;
  bench->add_option("--sizes", bench_options.sizes, "particle counts (default 1000 10000 100000)");
  bench->add_option("--seconds", bench_options.min_seconds, "minimum measured wall time per case (s)");
  bench->add_option("--steps", bench_options.steps, "measure exactly this many steps per case (for callgrind)");
  bench->add_option("--csv", bench_options.csv, "also write the results to this CSV file");
  bench->add_option("--case", bench_options.cases,
                    "cases to run: collapse, pile (default both), frames (the cost of a frame at four sizes)");

  CLI::App* compare = app.add_subcommand("compare", "two finished runs side by side (e.g. dry vs wet)");
  std::string run_a, run_b;
  double compare_every = 2.0;
  compare->add_option("run_a", run_a, "output folder of the first run")->required()->check(CLI::ExistingDirectory);
  compare->add_option("run_b", run_b, "output folder of the second run")->required()->check(CLI::ExistingDirectory);
  compare->add_option("--every", compare_every, "interval of the velocity table (s)");

  CLI::App* render = app.add_subcommand("render", "draw a finished run's frames again, without simulating");
  RenderOptions render_options;
  render->add_option("run", render_options.run_dir, "output folder of a run with frames")->required()->check(CLI::ExistingDirectory);
  render->add_option("-o,--output", render_options.output_dir, "folder for the frames and video (default RUN/render)");
  render->add_option("--colour", render_options.colour, "radius or speed");
  render->add_option("--view", render_options.view, "front or domain");
  render->add_option("--front-width", render_options.front_width, "metres across a front close-up");
  render->add_option("--rotation", render_options.rotation, "degrees to turn the scene before drawing");
  render->add_option("--fps", render_options.fps, "frames per second of the video");
  render->add_option("--width", render_options.width, "pixels (even)");
  render->add_option("--height", render_options.height, "pixels (even)");
  render->add_flag("--vectors", render_options.velocity_vectors, "draw velocity vectors");
  render->add_flag("--forces", render_options.force_vectors, "draw wall-element force vectors");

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
    if (*check) return check_command(check_file, parse_overrides(check_sets));
    if (*bench) return bench_command(bench_options);
    if (*compare) return compare_command(run_a, run_b, compare_every);
    if (*render) return render_command(render_options);
    if (run.scene_file.empty()) {
      std::cerr << app.help();
      return kExitBadInput;
    }
    run.overrides = parse_overrides(sets);
    return run_command(run);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
