// What the figures read from a run folder (src/plots/figure_inputs.h).
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/line_fit.h"
#include "io/csv_table.h"
#include "plot_test_support.h"
#include "plots/figure_inputs.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;
using namespace plot_test;

class FigureInputsTest : public PlotFolderTest {};

TEST_F(FigureInputsTest, TheSceneComesFromTheSummaryElseAProvenanceLineElseTheFolder) {
  write_slope_run(dir_ / "with", "from_summary", 5.0);
  EXPECT_EQ(load_run_folder(dir_ / "with").scene, "from_summary");
  write_slope_run(dir_ / "without", "from_provenance", 5.0, /*with_summary=*/false);
  EXPECT_EQ(load_run_folder(dir_ / "without").scene, "from_provenance");
  EXPECT_TRUE(load_run_folder(dir_ / "without").summary.is_null());
  fs::create_directories(dir_ / "bare_folder");
  EXPECT_EQ(load_run_folder(dir_ / "bare_folder").scene, "bare_folder");
}

TEST_F(FigureInputsTest, ADepositionIsARunWhoseSummaryHasADeposit) {
  write_deposition_run(dir_ / "deposition");
  write_slope_run(dir_ / "slope", "slope", 5.0);
  EXPECT_TRUE(load_run_folder(dir_ / "deposition").deposition);
  EXPECT_FALSE(load_run_folder(dir_ / "slope").deposition);
}

TEST_F(FigureInputsTest, BrokenFoldersAndSummariesThrow) {
  EXPECT_THROW(load_run_folder(dir_ / "no_such_run"), std::runtime_error);
  write(dir_ / "summary.json", "{\"scene\": ");
  try {
    load_run_folder(dir_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "summary.json is not valid JSON")) << e.what();
  }
}

TEST_F(FigureInputsTest, ReadIfPresentLeavesOutOnlyWhatIsMissing) {
  EXPECT_FALSE(read_if_present(dir_ / "mean_velocity.csv").has_value());
  fs::create_directories(dir_ / "head_radii.csv");
  EXPECT_THROW(read_if_present(dir_ / "head_radii.csv"), std::runtime_error);
}

TEST_F(FigureInputsTest, HeadLinesComeFromTheSummaryElseAreFittedToTheCsv) {
  write_slope_run(dir_ / "with", "with", 5.0);
  const RunFolder with = load_run_folder(dir_ / "with");
  const CsvTable radii = read_csv_table(dir_ / "with" / "head_radii.csv");
  const LineFit initial = head_line(with, radii, "initial", "radius_initial_m");
  EXPECT_EQ(initial.intercept, 0.2873);
  EXPECT_EQ(initial.slope, 0.0007);

  write_slope_run(dir_ / "without", "without", 5.0, /*with_summary=*/false);
  const RunFolder without = load_run_folder(dir_ / "without");
  const CsvTable csv = read_csv_table(dir_ / "without" / "head_radii.csv");
  const LineFit fitted = head_line(without, csv, "final", "radius_final_m");
  const LineFit expected = fit_line(csv.values("rank"), csv.values("radius_final_m"));
  EXPECT_EQ(fitted.intercept, expected.intercept);
  EXPECT_EQ(fitted.slope, expected.slope);
  EXPECT_EQ(fitted.points, 19u) << "rank 20 has no final radius";
  EXPECT_TRUE(drawable(fitted));
  EXPECT_FALSE(drawable(LineFit{}));
  EXPECT_EQ(max_rank(csv), 20.0);
}

TEST(FigureInputs, AnyValueNeedsAFiniteValueAndAPositiveCount) {
  const CsvTable t = parse_csv_table("a,n\n,1\n2,0\n", "t.csv");
  EXPECT_TRUE(any_value(t, "a"));
  EXPECT_FALSE(any_value(t, "a", "n"));
  EXPECT_FALSE(any_value(parse_csv_table("a\n\n", "empty.csv"), "a"));
  EXPECT_THROW(any_value(t, "missing"), std::runtime_error);
}

TEST(FigureInputs, NumberAtFollowsObjectKeys) {
  const nlohmann::json j = nlohmann::json::parse(R"({"a": {"b": 2.5, "s": "text"}, "list": [1]})");
  EXPECT_EQ(number_at(j, {"a", "b"}), 2.5);
  EXPECT_TRUE(std::isnan(number_at(j, {"a", "s"})));
  EXPECT_TRUE(std::isnan(number_at(j, {"a", "missing"})));
  EXPECT_TRUE(std::isnan(number_at(j, {"list", "x"})));
  EXPECT_EQ(json_at(j, {"a", "s"})->get<std::string>(), "text");
  EXPECT_EQ(json_at(j, {"nothing"}), nullptr);
}

TEST(FigureInputs, HeadLineTitleShowsInterceptAndSlope) {
  LineFit line;
  line.intercept = 0.2873;
  line.slope = -0.009;
  EXPECT_EQ(head_line_title("final fit", line), "final fit: r = 0.2873 m -9.00e-03 m x rank");
}

}  // namespace
}  // namespace debrisbox
