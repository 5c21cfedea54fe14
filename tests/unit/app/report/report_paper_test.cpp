// The paper's values the report sets beside ours (app/report/report_paper.h).
#include <gtest/gtest.h>

#include "app/report/report_paper.h"

namespace debrisbox {
namespace {

TEST(ReportPaper, EveryPaperNumberBesideItsOwnSibling) {
  const nlohmann::json summary = {
      {"analysis", {{"deposit", {{"length_m", 410.5}, {"paper_length_m", 400.0}, {"paper_max_thickness_m", 20.0}}}}},
      {"final", {{"paper_x", 1.0}}}};
  const std::vector<PaperValue> v = paper_values(summary);
  ASSERT_EQ(v.size(), 1u) << "a paper number without our own beside it is left out";
  EXPECT_EQ(v[0].where, "/analysis/deposit/length_m");
  EXPECT_EQ(v[0].ours, 410.5);
  EXPECT_EQ(v[0].paper, 400.0);
}

}  // namespace
}  // namespace debrisbox
