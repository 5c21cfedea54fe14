#include "app/calibrate/calibrate_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/calibrate/calibrate_campaign.h"
#include "app/calibrate/calibrate_report.h"
#include "app/calibrate/calibrate_search.h"
#include "app/exit_status.h"
#include "app/run/output_folder.h"
#include "app/sweep/sweep_progress.h"
#include "common/format.h"
#include "common/scene_error.h"
#include "io/atomic_file.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// The campaign's folder, locked, with the spec it was started with; SceneError when it holds another campaign
// without --resume, or with --resume one of another spec.
void claim_folder(const fs::path& dir, const CalibrationSpec& spec, bool resume) {
  const std::string text = read_file(spec.file);
  std::error_code ec;
  const fs::path kept = dir / "spec.json";
  if (fs::exists(kept, ec)) {
    if (!resume) {
      throw SceneError(spec.file, "-o", "a folder without a campaign, or --resume to continue the one in it",
                       dir.string() + " (it holds the campaign of " + kept.string() + ")");
    }
    if (read_file(kept) != text) {
      throw SceneError(spec.file, "", "the spec the campaign in " + dir.string() + " was started with (" + kept.string() + ")",
                       "another spec: start it in another folder");
    }
    return;
  }
  write_file_atomically(kept, text);
}

// The points of round `round`: the start's Halton points, then each round drawn around the points so far.
std::vector<UnitPoint> round_points(const CalibrationSpec& spec, int round, const std::vector<CampaignPoint>& so_far) {
  const std::size_t dims = spec.parameters.size();
  if (round == 0) return halton_points(static_cast<std::size_t>(spec.start), dims);
  std::vector<UnitPoint> points;
  std::vector<double> losses;
  for (const CampaignPoint& p : so_far) {
    points.push_back(p.u);
    losses.push_back(p.loss);
  }
  return draw_round(points, likelihood_weights(losses), static_cast<std::size_t>(spec.per_round), spec.seed, round);
}

struct Campaign {
  CalibrationSpec spec;
  std::vector<ScenePointers> scenes;
  fs::path dir;
  std::vector<CampaignPoint> points;
  CampaignSummary summary;
};

void write_tables(const Campaign& c) {
  write_file_atomically(c.dir / "points.csv", points_csv(c.spec, c.points));
  write_file_atomically(c.dir / "best.json", best_json(c.spec, c.scenes, c.points, c.summary));
}

std::size_t runs_per_round(const Campaign& c, std::size_t points) {
  return points * static_cast<std::size_t>(c.spec.seeds) * c.scenes.size();
}

void say_round(const Campaign& c, int round, std::size_t points, double elapsed, std::size_t runs_done) {
  const int rounds = c.spec.rounds + 1;
  std::size_t left = 0;
  for (int r = round; r < rounds; ++r) left += runs_per_round(c, static_cast<std::size_t>(r == 0 ? c.spec.start : c.spec.per_round));
  std::string eta;
  if (runs_done > 0) eta = ", about " + format_duration(elapsed / static_cast<double>(runs_done) * static_cast<double>(left)) + " left";
  const CampaignPoint* best = best_point(c.points);
  std::string so_far;
  if (best) so_far = "; best so far meets " + std::to_string(best->met) + " of " + std::to_string(c.spec.targets.size()) + " targets";
  std::fprintf(stderr, "calibrate %s: round %d of %d, %zu points x %d seeds x %zu scenes%s%s\n", c.spec.name.c_str(),
               round + 1, rounds, points, c.spec.seeds, c.scenes.size(), so_far.c_str(), eta.c_str());
}

// Every round; returns the signal that stopped it, 0, or -1 when a sweep was refused.
int run_rounds(Campaign& c, const CalibrateOptions& o, std::chrono::steady_clock::time_point start) {
  const RoundSettings settings{c.dir, o.cache_dir, o.jobs, o.quiet};
  for (int round = 0; round <= c.spec.rounds; ++round) {
    const std::vector<UnitPoint> points = round_points(c.spec, round, c.points);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet) say_round(c, round, points.size(), elapsed, c.summary.runs);
    int stop_signal = 0;
    bool refused = false;
    std::vector<CampaignPoint> done = run_round(c.spec, c.scenes, round, points, settings, stop_signal, refused);
    if (refused) return -1;
    if (stop_signal) return stop_signal;
    if (round == 0) {
      try {
        check_targets_found(c.spec, c.dir / "round-0");
      } catch (const SceneError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return -1;
      }
    }
    for (CampaignPoint& p : done) {
      c.summary.failed_runs += p.failed_runs;
      c.points.push_back(std::move(p));
    }
    c.summary.runs += runs_per_round(c, points.size());
    c.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    c.summary.complete = round == c.spec.rounds;
    write_tables(c);
  }
  return 0;
}

void print_closing(const Campaign& c, std::size_t plots, std::size_t scene_files) {
  const CampaignPoint* best = best_point(c.points);
  std::printf("calibrate %s: %zu points, %zu runs (%zu failed) in %s -> %s\n", c.spec.name.c_str(), c.points.size(),
              c.summary.runs, c.summary.failed_runs, format_duration(c.summary.wall_s).c_str(),
              (c.dir / "points.csv").string().c_str());
  if (!best) return;
  std::string values;
  for (std::size_t k = 0; k < c.spec.parameters.size(); ++k) {
    values += (k ? ", " : "") + c.spec.parameters[k].name + " = " + c.spec.parameters[k].text_at(best->u[k]);
  }
  std::printf("best: round %d point %zu meets %zu of %zu targets (%s): %s", best->round, best->index, best->met,
              c.spec.targets.size(), (c.dir / "best.json").string().c_str(), values.c_str());
  if (scene_files > 0) std::printf("; its scenes in %s", (c.dir / "best").string().c_str());
  if (plots > 0) std::printf("; %zu plots in %s", plots, (c.dir / "plots").string().c_str());
  std::printf("\n");
  for (std::size_t t = 0; t < c.spec.targets.size(); ++t) {
    const TargetResult& r = best->results[t];
    std::printf("  %-24s %12.6g ± %-10.3g %s  %s\n", c.spec.targets[t].name.c_str(), r.mean, r.spread,
                c.spec.targets[t].describe().c_str(), r.met ? "met" : "not met");
  }
}

}  // namespace

int calibrate_command(const CalibrateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Campaign c;
  std::unique_ptr<OutputFolder> folder;
  try {
    c.spec = load_calibration_spec(options.spec_file);
    if (options.jobs && *options.jobs < 1) throw SceneError(options.spec_file, "--jobs", "a number of runs at once >= 1", std::to_string(*options.jobs));
    c.scenes = plan_scenes(c.spec);
    c.dir = options.output_dir.empty() ? fs::path("out") / (c.spec.name + "-calibrate") : fs::path(options.output_dir);
    folder = std::make_unique<OutputFolder>(c.dir, false, options.quiet);
    claim_folder(c.dir, c.spec, options.resume);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  folder->clear_leftovers(false);
  const int stopped = run_rounds(c, options, start);
  if (stopped < 0) return kExitBadInput;
  if (stopped > 0) {
    write_tables(c);  // also when no round had ended yet
    if (!options.quiet) std::fprintf(stderr, "calibrate %s: stopped; continue with the same command and --resume\n", c.spec.name.c_str());
    return 128 + stopped;
  }
  std::size_t scene_files = 0;
  if (const CampaignPoint* best = best_point(c.points)) scene_files = write_best_scenes(c.dir, c.spec, c.scenes, *best).size();
  const std::size_t plots = options.no_plots ? 0 : plot_campaign(c.dir, c.spec, c.points);
  if (!options.quiet) print_closing(c, plots, scene_files);
  return kExitDone;
}

}  // namespace debrisbox
