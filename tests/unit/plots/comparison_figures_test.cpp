// The figures comparing two runs (plot_comparison, src/plots/comparison_figures.cpp).
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot_test_support.h"
#include "plots/plot_figures.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;
using namespace plot_test;

class ComparisonFiguresTest : public PlotFolderTest {};

TEST_F(ComparisonFiguresTest, PlotComparisonDrawsBothRunsWithRelativePaths) {
  REQUIRE_GNUPLOT();
  write_slope_run(dir_ / "dry", "synth_dry", 8.0);
  write_slope_run(dir_ / "wet", "synth_wet", 5.0);
  const fs::path out = dir_ / "compare";
  const std::vector<PlotResult> plots =
      plot_comparison((dir_ / "dry").string(), (dir_ / "wet").string(), out.string(), 800, 500);
  EXPECT_EQ(names(plots),
            (std::set<std::string>{"comparison_mean_velocity", "comparison_head_radii", "comparison_scattering"}));
  for (const PlotResult& p : plots) {
    EXPECT_EQ(fs::path(p.png).parent_path(), out / "plots");
    expect_png(p.png, 800, 500);
    const std::string gp = read_file(p.script);
    EXPECT_TRUE(contains(gp, "synth_dry") && contains(gp, "synth_wet")) << p.name;
    EXPECT_TRUE(contains(gp, "'../../dry/") && contains(gp, "'../../wet/")) << p.name;
    fs::remove(p.png);
    EXPECT_EQ(run_in(out / "plots", "gnuplot " + p.name + ".gp"), 0) << p.name;
    expect_png(p.png, 800, 500);
  }
  expect_only_figures(out / "plots");
  EXPECT_TRUE(contains(script_of(plots, "comparison_mean_velocity"), "Fig. 12"));
  // Fig. 31: one initial line (the runs start alike) and both final ones.
  const std::string hr = script_of(plots, "comparison_head_radii");
  EXPECT_TRUE(contains(hr, "Fig. 31"));
  EXPECT_TRUE(contains(hr, "a_initial = 0.2873"));
  EXPECT_FALSE(contains(hr, "a_initial_b"));
  EXPECT_TRUE(contains(hr, "a_final_a = 0.53") && contains(hr, "a_final_b = 0.5;"));
  EXPECT_TRUE(contains(script_of(plots, "comparison_scattering"), "'isolated'"));
}

TEST_F(ComparisonFiguresTest, RunsWithoutInputsGiveNoPlots) {
  // No gnuplot needed: nothing is drawn. Nor is a plots folder made.
  write(dir_ / "summary.json", "{\"scene\": {\"name\": \"empty\"}, \"analysis\": {}}\n");
  fs::create_directories(dir_ / "other");
  EXPECT_TRUE(plot_comparison(dir_.string(), (dir_ / "other").string(), dir_.string()).empty());
  EXPECT_FALSE(fs::exists(dir_ / "plots"));
}

TEST_F(ComparisonFiguresTest, MissingRunFolderThrows) {
  EXPECT_THROW(plot_comparison((dir_ / "a").string(), (dir_ / "b").string(), dir_.string()), std::runtime_error);
}

TEST_F(ComparisonFiguresTest, DifferentStartsGetASecondInitialLine) {
  REQUIRE_GNUPLOT();
  // Run B has no summary: its lines are fitted to its CSV, and its initial line is not run A's.
  write_slope_run(dir_ / "dry", "synth_dry", 8.0);
  write_slope_run(dir_ / "wet", "synth_wet", 5.0, /*with_summary=*/false);
  const fs::path out = dir_ / "compare";
  const std::vector<PlotResult> plots =
      plot_comparison((dir_ / "dry").string(), (dir_ / "wet").string(), out.string(), 640, 480);
  const std::string hr = script_of(plots, "comparison_head_radii");
  EXPECT_TRUE(contains(hr, "a_initial = 0.2873; b_initial = 0.0007  # m, m per rank, synth_dry"));
  EXPECT_TRUE(contains(hr, "a_initial_b = ")) << hr;
  EXPECT_TRUE(contains(hr, "'initial, synth_dry: r = 0.2873 m +7.00e-04 m x rank'")) << hr;
  EXPECT_TRUE(contains(hr, "'initial, synth_wet: r = ")) << hr;
  EXPECT_FALSE(contains(hr, "initial (both runs)"));
}

TEST_F(ComparisonFiguresTest, TheSameSceneTwiceIsToldApartByItsFolders) {
  REQUIRE_GNUPLOT();
  write_slope_run(dir_ / "first", "synth", 8.0);
  write_slope_run(dir_ / "second", "synth", 5.0);
  const std::vector<PlotResult> plots =
      plot_comparison((dir_ / "first").string(), (dir_ / "second").string(), (dir_ / "out").string(), 640, 480);
  const std::string mv = script_of(plots, "comparison_mean_velocity");
  EXPECT_TRUE(contains(mv, "synth (first) vs synth (second)")) << mv;
  EXPECT_TRUE(contains(mv, "title 'synth (first)'") && contains(mv, "title 'synth (second)'")) << mv;
}

TEST_F(ComparisonFiguresTest, RejectsBadSizes) {
  EXPECT_THROW(plot_comparison(dir_.string(), dir_.string(), dir_.string(), 15, 600), std::invalid_argument);
  EXPECT_THROW(plot_comparison(dir_.string(), dir_.string(), dir_.string(), 900, 20001), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
