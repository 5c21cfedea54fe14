// Drawing with gnuplot and the script text helpers (src/plots/gnuplot.h).
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot_test_support.h"
#include "plots/gnuplot.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;
using namespace plot_test;

class GnuplotTest : public PlotFolderTest {};

TEST_F(GnuplotTest, GnuplotFailureThrowsWithTheScriptAndKeepsTheEarlierPng) {
  REQUIRE_GNUPLOT();
  const fs::path plots = dir_ / "plots";
  const std::string good = "set xlabel 'x (m)'\nset ylabel 'y (m)'\nplot sin(x) title 'sin'\n";
  const PlotResult first = render_gnuplot(plots.string(), "fig", good, 320, 240);
  expect_png(first.png, 320, 240);
  const std::string before = read_file(first.png);

  try {
    render_gnuplot(plots.string(), "fig", "plot sin(x) with no_such_style\n", 320, 240);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), (plots / "fig.gp").string())) << e.what();
    // gnuplot's own message, pointing into the user's script rather than the temp copy run.
    EXPECT_TRUE(contains(e.what(), "\"fig.gp\"")) << e.what();
  }
  EXPECT_EQ(read_file(first.png), before);
  EXPECT_TRUE(contains(read_file(plots / "fig.gp"), "no_such_style")) << "the failed script is kept to debug";
  expect_only_figures(plots);
}

TEST_F(GnuplotTest, ScriptReadingAMissingCsvThrows) {
  REQUIRE_GNUPLOT();
  const fs::path plots = dir_ / "plots";
  EXPECT_THROW(render_gnuplot(plots.string(), "broken", "plot '../no_such.csv' using 1:2 with lines\n", 320, 240),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(plots / "broken.png"));
  expect_only_figures(plots);
}

TEST_F(GnuplotTest, RejectsBadSizesAndNames) {
  EXPECT_THROW(render_gnuplot(dir_.string(), "../escape", "plot x\n", 320, 240), std::invalid_argument);
  EXPECT_THROW(render_gnuplot(dir_.string(), "", "plot x\n", 320, 240), std::invalid_argument);
  EXPECT_THROW(render_gnuplot(dir_.string(), ".hidden", "plot x\n", 320, 240), std::invalid_argument);
  EXPECT_THROW(render_gnuplot(dir_.string(), "fig", "plot x\n", 15, 240), std::invalid_argument);
  EXPECT_THROW(check_plot_size(320, 20001), std::invalid_argument);
  EXPECT_NO_THROW(check_plot_size(16, 20000));
}

TEST_F(GnuplotTest, RenderAllReturnsTheFiguresInOrderAndThrowsTheFirstFailure) {
  REQUIRE_GNUPLOT();
  const fs::path plots = dir_ / "plots";
  std::vector<GnuplotFigure> figures;
  for (const char* name : {"a", "b", "c", "d", "e"}) figures.push_back({name, "plot x title 'x'\n"});
  const std::vector<PlotResult> drawn = render_gnuplot_all(plots, figures, 320, 240);
  ASSERT_EQ(drawn.size(), figures.size());
  for (std::size_t k = 0; k < figures.size(); ++k) {
    EXPECT_EQ(drawn[k].name, figures[k].name);
    expect_png(drawn[k].png, 320, 240);
  }
  figures[1].body = "plot x with no_such_style\n";
  figures[3].body = "plot x with another_bad_style\n";
  try {
    render_gnuplot_all(plots, figures, 320, 240);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), (plots / "b.gp").string())) << e.what();
  }
  expect_only_figures(plots);
}

TEST(GnuplotText, QuoteDoublesTheSingleQuote) {
  EXPECT_EQ(gnuplot::quote("plain"), "'plain'");
  EXPECT_EQ(gnuplot::quote("it's"), "'it''s'");
  EXPECT_EQ(gnuplot::quote(""), "''");
}

TEST(GnuplotText, NumbersKeepTenDigitsAndSpellNaN) {
  EXPECT_EQ(gnuplot::number(0.2873), "0.2873");
  EXPECT_EQ(gnuplot::number(-0.009), "-0.009");
  EXPECT_EQ(gnuplot::number(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(gnuplot::number(3.5e6), "3500000");
  EXPECT_EQ(gnuplot::number(NAN), "NaN");
  EXPECT_EQ(gnuplot::number(INFINITY), "NaN");
}

TEST(GnuplotText, DataPathIsRelativeToThePlotsFolder) {
  const fs::path root = fs::temp_directory_path() / "debrisbox_data_path_test";
  EXPECT_EQ(gnuplot::data_path(root / "run" / "plots", root / "run" / "series.csv"), "../series.csv");
  EXPECT_EQ(gnuplot::data_path(root / "wet" / "plots", root / "dry" / "head_radii.csv"), "../../dry/head_radii.csv");
}

TEST(GnuplotText, TopLeftKeyStretchesTheRangeByTheKeysHeight) {
  // 2 rows in a 600 px image: f = (17 * 2 + 12) / 510 of the plot area, the offset f / (1 - f) = 0.0991.
  EXPECT_EQ(gnuplot::top_left_key(2, 600), "set key top left Left reverse box opaque\nset offsets 0, 0, graph 0.099, 0\n");
  // The key never claims more than 60 % of the height.
  EXPECT_EQ(gnuplot::top_left_key(100, 200), "set key top left Left reverse box opaque\nset offsets 0, 0, graph 1.500, 0\n");
}

}  // namespace
}  // namespace debrisbox
