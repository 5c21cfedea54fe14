// The figures of one run (plot_run, src/plots/run_figures.cpp), drawn from synthetic run folders.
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

class RunFiguresTest : public PlotFolderTest {};

TEST_F(RunFiguresTest, PlotRunDrawsEveryFigureAsAPngOfTheStatedSize) {
  REQUIRE_GNUPLOT();
  const fs::path run = dir_ / "wet";
  write_slope_run(run, "synth_wet", 5.0);
  const std::vector<PlotResult> plots = plot_run(run.string(), 640, 480);
  EXPECT_EQ(names(plots), kSlopeFigures);
  for (const PlotResult& p : plots) {
    EXPECT_EQ(fs::path(p.png), run / "plots" / (p.name + ".png"));
    EXPECT_EQ(fs::path(p.script), run / "plots" / (p.name + ".gp"));
    expect_png(p.png, 640, 480);
    EXPECT_TRUE(fs::is_regular_file(p.script)) << p.script;
  }
  expect_only_figures(run / "plots");
}

TEST_F(RunFiguresTest, DefaultSizeIs900By600) {
  REQUIRE_GNUPLOT();
  write_deposition_run(dir_);
  const std::vector<PlotResult> plots = plot_run(dir_.string());
  ASSERT_EQ(plots.size(), 1u);
  expect_png(plots[0].png, 900, 600);
}

TEST_F(RunFiguresTest, ScriptsAreSelfContainedAndRedrawFromThePlotsFolder) {
  REQUIRE_GNUPLOT();
  const fs::path run = dir_ / "wet";
  write_slope_run(run, "synth_wet", 5.0);
  const std::vector<PlotResult> plots = plot_run(run.string(), 700, 500);
  ASSERT_FALSE(plots.empty());
  for (const PlotResult& p : plots) {
    const std::string gp = read_file(p.script);
    EXPECT_TRUE(contains(gp, "set terminal pngcairo size 700,500")) << p.name;
    EXPECT_TRUE(contains(gp, "set output '" + p.name + ".png'")) << p.name;
    EXPECT_TRUE(contains(gp, "set datafile separator ','")) << p.name;
    EXPECT_TRUE(contains(gp, "set datafile commentschars '#'")) << p.name;
    EXPECT_TRUE(contains(gp, "'../")) << p.name << " does not read the run's CSVs by relative path";
    EXPECT_FALSE(contains(gp, dir_.string())) << p.name << " names an absolute path";
    EXPECT_TRUE(contains(gp, "set xlabel") && contains(gp, "set ylabel") && contains(gp, "set title")) << p.name;

    fs::remove(p.png);
    EXPECT_EQ(run_in(run / "plots", "gnuplot " + p.name + ".gp"), 0) << p.name;
    expect_png(p.png, 700, 500);
  }
  // A moved run folder keeps working plots: the scripts depend only on the folder's layout.
  const fs::path moved = dir_ / "moved";
  fs::rename(run, moved);
  fs::remove(moved / "plots" / "passes.png");
  EXPECT_EQ(run_in(moved / "plots", "gnuplot passes.gp"), 0);
  expect_png(moved / "plots" / "passes.png", 700, 500);
}

TEST_F(RunFiguresTest, FiguresNameTheirFigureNumberSceneUnitsAndFittedValues) {
  REQUIRE_GNUPLOT();
  const fs::path run = dir_ / "wet";
  write_slope_run(run, "synth_wet", 5.0);
  const std::vector<PlotResult> plots = plot_run(run.string(), 640, 480);

  const std::string mv = script_of(plots, "mean_velocity");
  EXPECT_TRUE(contains(mv, "Fig. 12") && contains(mv, "synth_wet"));
  EXPECT_TRUE(contains(mv, "'time t (s)'") && contains(mv, "(m/s)'"));
  EXPECT_FALSE(contains(mv, "head_sample"));

  // u_s, the fitted h (not the section's top, 0.5 m higher) and R^2 of each time come from
  // profile_fits.csv (t = 3: h = 7, u_s = 5 * 6); t = 4.5 has no fit. The points exclude the empty
  // layers; the fitted ones carry their spread as error bars, the sparse ones are drawn open.
  const std::string vp = script_of(plots, "velocity_profiles");
  EXPECT_TRUE(contains(vp, "Figs 5, 6"));
  EXPECT_TRUE(contains(vp, "us * (1 - (1 - z/h)**1.5)"));
  EXPECT_TRUE(contains(vp, "t2 = 3; us2 = 30; h2 = 7; r2_2 = 0.95"));
  EXPECT_TRUE(contains(vp, "t3 = 4.5  # s (no Takahashi fit at this time)"));
  EXPECT_TRUE(contains(vp, "column('count') > 0"));
  EXPECT_TRUE(contains(vp, "column('fitted') == 1 ? column('u_mean_m_per_s')"));
  EXPECT_TRUE(contains(vp, "column('u_std_m_per_s') : 0) with xerrorbars"));
  EXPECT_TRUE(contains(vp, "column('fitted') == 0 ? column('u_mean_m_per_s') : NaN):'z_mid_m' with points"));
  EXPECT_TRUE(contains(vp, "layers of >= 5 particles (fitted)"));
  EXPECT_TRUE(contains(vp, "R² = %.2f"));
  EXPECT_TRUE(contains(vp, "[z=0:h2]"));
  EXPECT_FALSE(contains(vp, "[z=0:h3]"));
  EXPECT_TRUE(contains(vp, "'flow velocity u (m/s)'") && contains(vp, "'height above the bed z (m)'"));

  const std::string force = script_of(plots, "wall_force_dam");
  EXPECT_TRUE(contains(force, "Fig. 17"));
  EXPECT_TRUE(contains(force, "F_design = 3.5  # MN/m"));
  EXPECT_TRUE(contains(force, "design estimate"));
  // The dense core's numbers and the measured forces as multiples of F.
  EXPECT_TRUE(contains(force, "v_design = 12; h_design = 2.5; c_design = 0.35"));
  EXPECT_TRUE(contains(force, "peak_to_F = 4; mean_to_F = 1.5"));
  EXPECT_TRUE(contains(force, "measured: peak = %.1f F, mean after impact = %.1f F"));
  EXPECT_TRUE(contains(force, "'../wall_dam.csv'"));
  EXPECT_TRUE(contains(force, "(MN/m)'"));
  const std::string moment = script_of(plots, "wall_moment_dam");
  EXPECT_TRUE(contains(moment, "Fig. 18") && contains(moment, "moment_mean_Nm_per_m"));
  EXPECT_TRUE(contains(script_of(plots, "wall_runup_dam"), "'../wall_dam_runup.csv'"));

  EXPECT_TRUE(contains(script_of(plots, "passes"), "Fig. 26"));
  const std::string hr = script_of(plots, "head_radii");
  EXPECT_TRUE(contains(hr, "Figs 27-30"));
  EXPECT_TRUE(contains(hr, "a_initial = 0.2873; b_initial = 0.0007"));
  EXPECT_TRUE(contains(hr, "a_final = 0.5; b_final = -0.009"));
  EXPECT_TRUE(contains(hr, "n_head = 20"));

  const std::string ho = script_of(plots, "head_overturn");
  EXPECT_TRUE(contains(ho, "Conclusion (5)") && contains(ho, "(synth_wet)"));
  EXPECT_TRUE(contains(ho, "'../head_overturn.csv'"));
  EXPECT_TRUE(contains(ho, "C = 0.3333333333; C_through = 0.3333333333"));
  for (const char* c : {"'forward_rotation'", "'laid_down'", "'lifted'", "'through_down'", "'through_up'"}) {
    EXPECT_TRUE(contains(ho, c)) << c;
  }
  EXPECT_TRUE(contains(ho, "set multiplot layout 2,1") && contains(ho, "unset multiplot"));
}

TEST_F(RunFiguresTest, DepositionAddsTheHeadSampleVelocityAsFig24) {
  REQUIRE_GNUPLOT();
  write_deposition_run(dir_);
  const std::vector<PlotResult> plots = plot_run(dir_.string(), 640, 480);
  ASSERT_EQ(names(plots), std::set<std::string>{"mean_velocity"});
  const std::string gp = script_of(plots, "mean_velocity");
  EXPECT_TRUE(contains(gp, "Fig. 24") && contains(gp, "(deposition)"));
  // Rows without a head sample are left out rather than drawn as zero velocity.
  EXPECT_TRUE(contains(gp, "column('head_sample_count') > 0 ? column('head_sample_mean_velocity_m_per_s') : NaN"));
  expect_png(plots[0].png, 640, 480);
}

TEST_F(RunFiguresTest, WithoutSummaryTheSceneComesFromTheProvenanceAndLinesFromTheCsv) {
  REQUIRE_GNUPLOT();
  const fs::path run = dir_ / "folder_name";
  write_slope_run(run, "from_provenance", 2.0, /*with_summary=*/false);
  const std::vector<PlotResult> plots = plot_run(run.string(), 640, 480);
  // No design estimate without the summary, but the wall's measurements are still drawn.
  EXPECT_EQ(names(plots), kSlopeFigures);
  EXPECT_TRUE(contains(script_of(plots, "mean_velocity"), "(from_provenance)"));
  EXPECT_FALSE(contains(script_of(plots, "wall_force_dam"), "F_design"));
  const std::string hr = script_of(plots, "head_radii");
  EXPECT_TRUE(contains(hr, "a_initial = ") && contains(hr, "a_final = "));
}

TEST_F(RunFiguresTest, ProfilesOfRunsBeforeTheDepthFitAreStillDrawn) {
  // 0.4.0's CSVs: no spread, no fitted flag, h the section's top (depth_m). Drawn as points with their fit.
  REQUIRE_GNUPLOT();
  write_profiles_before_the_depth_fit(dir_, "old");
  const std::vector<PlotResult> plots = plot_run(dir_.string(), 640, 480);
  ASSERT_EQ(names(plots), std::set<std::string>{"velocity_profiles"});
  const std::string vp = script_of(plots, "velocity_profiles");
  EXPECT_TRUE(contains(vp, "t1 = 2; us1 = 8; h1 = 4; r2_1 = NaN"));
  EXPECT_FALSE(contains(vp, "xerrorbars"));
  EXPECT_FALSE(contains(vp, "R²"));
  expect_png(plots[0].png, 640, 480);
}

TEST_F(RunFiguresTest, RunWithoutInputsGivesNoPlots) {
  // No gnuplot needed: nothing is drawn. Nor is a plots folder made.
  EXPECT_TRUE(plot_run(dir_.string()).empty());
  write(dir_ / "summary.json", "{\"scene\": {\"name\": \"empty\"}, \"analysis\": {}}\n");
  EXPECT_TRUE(plot_run(dir_.string()).empty());
  EXPECT_FALSE(fs::exists(dir_ / "plots"));
}

TEST_F(RunFiguresTest, MissingRunFolderThrows) {
  EXPECT_THROW(plot_run((dir_ / "no_such_run").string()), std::runtime_error);
}

TEST_F(RunFiguresTest, CsvWithoutANeededColumnThrowsNamingFileAndColumn) {
  write(dir_ / "mean_velocity.csv", provenance("x") + "time_s,mean_speed_m_per_s\n0,1\n0.1,2\n");
  try {
    plot_run(dir_.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "mean_velocity.csv")) << e.what();
    EXPECT_TRUE(contains(e.what(), "mean_flow_velocity_m_per_s")) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "plots"));
}

TEST_F(RunFiguresTest, NonNumericCellThrowsWithItsLine) {
  write(dir_ / "passes_by_radius.csv",
        provenance("x") + "radius_lo_m,radius_hi_m,count,mean_passes\n0.15,0.2,78,4\n0.2,0.25,oops,3\n");
  try {
    plot_run(dir_.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "passes_by_radius.csv line 4")) << e.what();
  }
}

TEST_F(RunFiguresTest, UnreadableCsvPathThrows) {
  // A CSV path that exists but is not a readable file is a broken run, not a figure to leave out.
  fs::create_directories(dir_ / "head_radii.csv");
  EXPECT_THROW(plot_run(dir_.string()), std::runtime_error);
  fs::remove(dir_ / "head_radii.csv");
  write(dir_ / "summary.json", "{\"scene\": ");
  EXPECT_THROW(plot_run(dir_.string()), std::runtime_error);
}

TEST_F(RunFiguresTest, RejectsBadSizes) {
  EXPECT_THROW(plot_run(dir_.string(), 0, 600), std::invalid_argument);
  EXPECT_THROW(plot_run(dir_.string(), 900, 100000), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
