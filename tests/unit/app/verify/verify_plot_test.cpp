// The frontier figure of `debrisbox verify` (src/app/verify/verify_plot.h) for the hand-made study of
// study_fixture.h: its data in a datablock per scene (largest error, CPU time, variant, within, median), the line at
// a third of the seed spread, and the picture drawn by gnuplot.
#include "app/verify/verify_plot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "unit/app/verify/study_fixture.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using verify_test::flow_study;

TEST(VerifyPlot, EachSceneIsADatablockOfItsVariants) {
  const std::string f = frontier_figure({flow_study()});
  EXPECT_CONTAINS(f, "set title 'debrisbox verify: CPU time against the largest error (1 scene)'\n");
  EXPECT_CONTAINS(f, "$scene1 << EOD\n# largest error (seed spreads), CPU time (s), variant, within the criterion, "
                     "perturbations' median\n0,12,reference,1,0\n0.25,6,dt_x2,1,0\n0.5,3,dt_x4,0,0\n");
  EXPECT_CONTAINS(f, "\n0.1,12,perturbation_median,0,1\nEOD\n");
  EXPECT_CONTAINS(f, "set arrow from 0.3333333333, graph 0 to 0.3333333333, graph 1 nohead");
  EXPECT_CONTAINS(f, "title 'flow: within the criterion'");
  SceneStudy other = flow_study();
  other.name = "other, with a comma";
  other.verdicts[1].cpu_s = 0;  // no CPU time: not on the log axis
  const std::string two = frontier_figure({flow_study(), other});
  EXPECT_CONTAINS(two, "(2 scenes)");
  EXPECT_CONTAINS(two, "$scene2 << EOD\n");
  EXPECT_CONTAINS(two, "\n0.25,NaN,dt_x2,1,0\n");
  EXPECT_CONTAINS(two, "title 'other, with a comma: within the criterion'");
}

TEST(VerifyPlot, TheFigureIsDrawn) {
  test_support::TempDir dir("verify_plot");
  const PlotResult p = plot_frontier(dir / "plots", {flow_study()});
  EXPECT_EQ(p.name, "frontier");
  EXPECT_GT(std::filesystem::file_size(p.png), 1000u);
  EXPECT_TRUE(std::filesystem::exists(p.script));
}

}  // namespace
}  // namespace debrisbox
