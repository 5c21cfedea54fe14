#include "app/verify/verify_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <memory>

#include "app/run/output_folder.h"
#include "app/run/run_scene.h"
#include "app/sweep/sweep_progress.h"
#include "app/verify/analytic/analytic_cases.h"
#include "app/verify/analytic/analytic_report.h"
#include "app/verify/verify_advice.h"
#include "app/verify/verify_plan.h"
#include "app/verify/verify_plot.h"
#include "app/verify/verify_report.h"
#include "app/verify/verify_runs.h"
#include "app/verify/verify_study.h"
#include "app/verify/verify_tables.h"
#include "common/format.h"
#include "common/scene_error.h"
#include "io/atomic_file.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

const char* const kQuickScenes[] = {"verify/small_flow.json"};
const char* const kFullScenes[] = {"dry_avalanche.json", "debris_flow.json", "wall_impact.json", "deposition.json"};

fs::path source_scenes() { return kSourceScenesDir; }

// Everything the study needs, checked before any run.
struct VerifySetup {
  fs::path dir;
  StudySettings settings;
  std::vector<SceneStudyPlan> plans;
  std::string mode;
};

VerifySetup prepare(const VerifyOptions& o) {
  VerifySetup s;
  const int seeds = o.seeds.value_or(o.quick ? kQuickSeeds : kFullSeeds);
  if (seeds < 2) throw SceneError("", "--seeds", "at least 2 seeds (a spread needs two runs)", std::to_string(seeds));
  if (o.jobs && *o.jobs < 1) throw SceneError("", "--jobs", "a number of runs at once >= 1", std::to_string(*o.jobs));
  s.mode = o.quick ? "quick" : "full";
  s.dir = o.output_dir.empty() ? fs::path("out") / "verify" : fs::path(o.output_dir);
  s.settings = StudySettings{s.dir, o.cache_dir, o.jobs, seeds, seeds, kPerturbationDisplacement, o.quiet};
  for (const std::string& file : verify_scene_files(o.quick)) s.plans.push_back(plan_scene_study(file, o.quick));
  return s;
}

std::string command_text(const VerifySetup& s) {
  return "debrisbox verify" + std::string(s.mode == "quick" ? " --quick" : "") + " -o " + s.dir.string() +
         " --seeds " + std::to_string(s.settings.seeds);
}

std::vector<std::string> comments(const VerifySetup& s, const char* table) {
  std::string scenes;
  for (const SceneStudyPlan& p : s.plans) scenes += (scenes.empty() ? "" : ", ") + p.name + " (" + p.file + ")";
  return {std::string("debrisbox ") + kVersion + ", verify (" + s.mode + "), " + table + ": " + scenes,
          "run as: " + command_text(s) + "; per scene " + std::to_string(s.settings.seeds) +
              " generator seeds of the chain's root (the first is the reference), " +
              std::to_string(s.settings.perturbations) + " perturbations of the reference assembly by " +
              format_double(s.settings.displacement, "%.3g") + " m, and variants of the scene asked for only",
          "criterion: " + criterion_text(),
          "spreads are sample standard deviations (n - 1); errors |value - reference| / spread; nan: not "
          "computed (a run that did not finish, fewer than two values); empty: nothing to compute (a variant this scene "
          "did not run, the verdict of the perturbations' median, which is no run)"};
}

VerifyResult result_of(const VerifySetup& s, const std::vector<SceneStudy>& studies) {
  VerifyResult r;
  r.version = kVersion;
  r.mode = s.mode;
  r.displacement = s.settings.displacement;
  r.criterion = criterion_text();
  for (const SceneStudy& st : studies) r.families.push_back(family_advice(st));
  return r;
}

void write_outputs(const VerifySetup& s, const std::vector<SceneStudy>& studies) {
  write_file_atomically(s.dir / "scenes.csv", scenes_csv(comments(s, "scenes.csv"), studies));
  write_file_atomically(s.dir / "frontier.csv", frontier_csv(comments(s, "frontier.csv"), studies));
  write_file_atomically(s.dir / "verify.json", verify_json(result_of(s, studies)));
}

bool draw_frontier(const VerifySetup& s, const std::vector<SceneStudy>& studies) {
  try {
    plot_frontier(s.dir / "plots", studies);
    return true;
  } catch (const std::exception& e) {
    std::cerr << "warning: no frontier plot: " << e.what() << "\n";
    return false;
  }
}

// A run the study needed that did not finish: any seed or perturbation, a variant that failed other than by
// the watchdog (which makes it a result: that variant is not usable).
bool any_failure(const SceneRuns& runs) {
  for (const auto* group : {&runs.seeds, &runs.perturbations}) {
    for (const RunRecord& r : *group) {
      if (!r.done()) return true;
    }
  }
  for (const RunRecord& r : runs.variants) {
    if (!r.done() && !(r.status && *r.status == kExitWatchdog)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> verify_scene_files(bool quick) {
  std::vector<std::string> files;
  const auto add = [&](const char* name) {
    const fs::path here = fs::path("scenes") / name;
    std::error_code ec;
    files.push_back((fs::exists(here, ec) ? here : source_scenes() / name).string());
  };
  if (quick) {
    for (const char* n : kQuickScenes) add(n);
  } else {
    for (const char* n : kFullScenes) add(n);
  }
  return files;
}

// The analytic part: every case at every ratio of kVerifyRatios under both schemes (about a second, so --quick
// runs it whole),
// analytic.csv, analytic_order.csv and plots/analytic_error.png into `dir`, and the tables on stdout. Its
// tolerances are asserted by `ctest -L verify` (tests/verify/analytic_test.cpp); here it reports.
int run_analytic_part(const VerifyOptions& options, const fs::path& dir) {
  const std::vector<double> ratios(std::begin(kVerifyRatios), std::end(kVerifyRatios));
  std::vector<AnalyticResult> results = run_analytic_suite(ratios, VelocityScheme::semi_implicit);
  const std::vector<AnalyticResult> lagged = run_analytic_suite(ratios, VelocityScheme::lagged);
  results.insert(results.end(), lagged.begin(), lagged.end());
  write_analytic_report(dir, results, std::cerr);
  if (!options.quiet) {
    std::printf("analytic part: error against the closed form at dt/dt_c = 0.01 .. 0.2 -> %s\n%s\n%s\n",
                (dir / "analytic.csv").string().c_str(), analytic_table(results).c_str(),
                order_table(observed_orders(results)).c_str());
  }
  return kExitDone;
}

int verify_command(const VerifyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  VerifySetup s;
  std::unique_ptr<OutputFolder> folder;
  try {
    s = prepare(options);
    folder = std::make_unique<OutputFolder>(s.dir, false, options.quiet);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  folder->clear_leftovers(false);
  int status = run_analytic_part(options, s.dir);
  std::vector<SceneStudy> studies;
  int signal = 0;
  for (const SceneStudyPlan& plan : s.plans) {
    const SceneRuns runs = run_scene_study(plan, s.settings);
    studies.push_back(study_scene(plan, runs));
    write_outputs(s, studies);
    if (any_failure(runs) && status == kExitDone) status = kExitFailure;
    if (!options.quiet) std::printf("%s", scene_report(studies.back(), result_of(s, studies)).c_str());
    std::fflush(stdout);
    if ((signal = runs.stop_signal) != 0) break;
  }
  const bool plotted = draw_frontier(s, studies);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet) {
    std::printf("verify (%s): %zu scenes in %s -> %s (scenes.csv, frontier.csv, verify.json%s)\n", s.mode.c_str(),
                studies.size(), format_duration(wall).c_str(), s.dir.string().c_str(),
                plotted ? ", plots/frontier.png" : "");
  }
  if (signal) return 128 + signal;
  return status;
}

}  // namespace debrisbox
