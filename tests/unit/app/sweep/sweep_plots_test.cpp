// The sweep's figures (src/app/sweep/sweep_plots.h): which are drawn, the curves and their points (mean and
// sample standard deviation over the seeds), axes for numeric, wide-ranging and textual values, and PNGs
// that gnuplot draws again from the scripts.
#include "app/sweep/sweep_plots.h"

#include <gtest/gtest.h>

#include "unit/plots/plot_test_support.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using plot_test::contains;

// A 2 x 2 grid (dt numeric over a factor 100, a textual mode) with two seeds per point; speed depends on
// both, front is the same everywhere, run 3 failed.
std::vector<SweepResult> grid_results(const std::vector<SweepParameter>& params) {
  std::vector<SweepResult> results;
  for (const SweepRun& run : sweep_runs(params, 2)) {
    SweepResult r;
    r.run = run;
    r.seed = 10 + run.seed_offset;
    r.status = run.index == 3 ? 2 : 0;
    if (run.index != 3) {
      r.headlines = {{"final.mean_speed", 1.0 + run.values[0] + 10.0 * run.values[1] + run.seed_offset},
                     {"final.front", 5.0}};
    } else {
      r.message = "failed";
    }
    results.push_back(r);
  }
  return results;
}

const std::vector<SweepParameter> kParams = parse_sweep_parameters({"/time/dt=1e-5,1e-3", "/mode=soft,hard", "/fixed=1"});

TEST(SweepFigures, EachVaryingHeadlineAgainstEachSweptParameter) {
  const std::vector<GnuplotFigure> figures = sweep_figures("box", kParams, grid_results(kParams), 2);
  std::vector<std::string> names;
  for (const GnuplotFigure& f : figures) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"final.mean_speed_vs_time_dt", "final.mean_speed_vs_mode"}))
      << "the constant front and the single-valued /fixed have none";
}

TEST(SweepFigures, PointsAreMeansWithSampleDeviationsOneCurvePerOtherValue) {
  const std::vector<GnuplotFigure> figures = sweep_figures("box", kParams, grid_results(kParams), 2);
  ASSERT_EQ(figures.size(), 2u);
  const std::string& dt = figures[0].body;
  EXPECT_TRUE(contains(dt, "set logscale x")) << dt;
  // /mode = soft: dt 1e-5 -> runs 1, 2 (mean 1.5, sd 0.7071); dt 1e-3 -> runs 2, 3.
  EXPECT_TRUE(contains(dt, "$mean1 << EOD\n# x, mean, sample standard deviation, runs\n1e-05,1.5,0.7071067812,2\n0.001,2.5,0.7071067812,2\n")) << dt;
  // /mode = hard: dt 1e-5 -> run 0 of the point only (its second run failed).
  EXPECT_TRUE(contains(dt, "$mean2 << EOD\n# x, mean, sample standard deviation, runs\n1e-05,11,0,1\n0.001,12.5,0.7071067812,2\n")) << dt;
  EXPECT_TRUE(contains(dt, "title '/mode = soft (mean ± 1 sd)'")) << dt;
  EXPECT_TRUE(contains(dt, "with yerrorlines")) << dt;
  const std::string& mode = figures[1].body;
  EXPECT_TRUE(contains(mode, "set xtics ('soft' 0, 'hard' 1)")) << mode;
  EXPECT_FALSE(contains(mode, "logscale")) << mode;
}

TEST(SweepFigures, WithNothingSweptEachSeedIsAPointBesideTheirMeanAndSpread) {
  const std::vector<SweepParameter> none;
  std::vector<SweepResult> results;
  for (const SweepRun& run : sweep_runs(none, 3)) {
    SweepResult r;
    r.run = run;
    r.seed = 1 + run.seed_offset;
    r.status = 0;
    r.headlines = {{"final.mean_speed", 2.0 * run.seed_offset}};
    results.push_back(r);
  }
  const std::vector<GnuplotFigure> seeds = sweep_figures("box", none, results, 3);
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_EQ(seeds[0].name, "final.mean_speed_vs_seed");
  EXPECT_TRUE(contains(seeds[0].body, "$mean1 using 1:2 with points")) << seeds[0].body;
  EXPECT_TRUE(contains(seeds[0].body, "m = 2  # the mean over the seeds\nsd = 2  #")) << "of 0, 2, 4: " << seeds[0].body;
  EXPECT_TRUE(contains(seeds[0].body, "m with lines")) << seeds[0].body;
  EXPECT_TRUE(sweep_figures("box", none, {results[0]}, 1).empty()) << "one run: nothing to plot";
}

TEST(SweepFigures, ASeedFigureIsDrawn) {
  REQUIRE_GNUPLOT();
  test_support::TempDir dir("sweep_plots");
  std::vector<SweepResult> results;
  for (const SweepRun& run : sweep_runs({}, 3)) {
    SweepResult r;
    r.run = run;
    r.seed = 1 + run.seed_offset;
    r.status = 0;
    r.headlines = {{"final.mean_speed", 1.0 + run.seed_offset * run.seed_offset}};
    results.push_back(r);
  }
  const std::vector<PlotResult> plots = plot_sweep(dir.path(), "box", {}, results, 3);
  ASSERT_EQ(plots.size(), 1u);
  plot_test::expect_png(plots[0].png, 800, 500);
}

TEST(SweepFigures, DrawnPngsAndScriptsThatRunAgain) {
  REQUIRE_GNUPLOT();
  test_support::TempDir dir("sweep_plots");
  const std::vector<PlotResult> plots = plot_sweep(dir.path(), "box", kParams, grid_results(kParams), 2);
  ASSERT_EQ(plots.size(), 2u);
  for (const PlotResult& p : plots) {
    plot_test::expect_png(p.png, 800, 500);
    EXPECT_EQ(plot_test::run_in(dir.path(), "gnuplot " + std::filesystem::path(p.script).filename().string()), 0);
  }
}

}  // namespace
}  // namespace debrisbox
