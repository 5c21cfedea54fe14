// The figure of a demo's lesson (src/plots/lesson_figure.h) from a hand-made run folder: lesson.csv's first column
// as x and a curve per other column, labelled as the measure's plot block says (the column names without one), the
// question in the title; nothing without lesson.csv or its rows.
#include "plots/lesson_figure.h"

#include <gtest/gtest.h>

#include <string>

#include "plots/figure_inputs.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::TempDir;
using test_support::write_text;

RunFolder run(const TempDir& dir, const std::string& lesson_json) {
  write_text(dir / "summary.json", R"({"scene": {"name": "bounce"}, "lesson": )" + lesson_json + "}");
  return load_run_folder(dir.path());
}

TEST(LessonFigure, EveryColumnAfterTheFirstIsACurveLabelledAsThePlotBlockSays) {
  TempDir dir("lesson_figure");
  write_text(dir / "lesson.csv", "# p\nbounce,height_m,closed_form_m\n1,0.5,0.49\n2,0.25,0.24\n");
  const RunFolder r = run(dir, R"j({"question": "How high?", "measured": {"plot": {"x": "bounce number",
      "y": "height (m)", "curves": ["measured", "e^2n h0"]}}})j");
  const std::optional<GnuplotFigure> f = lesson_figure(r, 600);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->name, "lesson");
  EXPECT_CONTAINS(f->body, "data = '../lesson.csv'\n");
  EXPECT_CONTAINS(f->body, "set title 'How high? (bounce)' noenhanced\n");
  EXPECT_CONTAINS(f->body, "set xlabel 'bounce number' noenhanced\nset ylabel 'height (m)' noenhanced\n");
  EXPECT_CONTAINS(f->body, "plot data using 'bounce':'height_m' with lines lw 2 title 'measured' noenhanced, \\\n"
                           "     data using 'bounce':'closed_form_m' with lines lw 2 title 'e^2n h0' noenhanced\n");
}

TEST(LessonFigure, WithoutAPlotBlockTheColumnNamesAreTheLabels) {
  TempDir dir("lesson_figure");
  write_text(dir / "lesson.csv", "time_s,speed_m_per_s\n0,0\n1,2\n");
  const std::optional<GnuplotFigure> f = lesson_figure(run(dir, R"({"measured": {}})"), 600);
  ASSERT_TRUE(f);
  EXPECT_CONTAINS(f->body, "set title 'lesson (bounce)' noenhanced\n");
  EXPECT_CONTAINS(f->body, "set xlabel 'time_s' noenhanced\nset ylabel 'speed_m_per_s' noenhanced\n")
      << "one curve: its column names the y axis";
  EXPECT_CONTAINS(f->body, "title 'speed_m_per_s' noenhanced\n");
}

TEST(LessonFigure, NoLessonCsvOrNoRowsIsNoFigure) {
  TempDir dir("lesson_figure");
  EXPECT_FALSE(lesson_figure(run(dir, "{}"), 600));
  write_text(dir / "lesson.csv", "# p\ntime_s,speed_m_per_s\n");
  EXPECT_FALSE(lesson_figure(run(dir, "{}"), 600));
  write_text(dir / "lesson.csv", "time_s\n1\n");
  EXPECT_FALSE(lesson_figure(run(dir, "{}"), 600)) << "a column alone has no curve";
}

}  // namespace
}  // namespace debrisbox
