// What `debrisbox verify` leaves of its analytic part (src/app/verify/analytic/analytic_report.h), from made-up
// results: analytic.csv with its quoted cells and "nan", analytic_order.csv with nan where no order was fitted,
// the error plot (no line for a quantity that is exact everywhere, reference slopes through the finest
// step's errors), the terminal tables, and the files written, a missing gnuplot costing only the plot.
#include "app/verify/analytic/analytic_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "plots/gnuplot.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"
#include "version.h"

namespace debrisbox {
namespace {

using test_support::read_text;

AnalyticResult result(const std::string& quantity, int order, double ratio, double error) {
  AnalyticResult r;
  r.scheme = "lagged";
  r.case_name = "impact";
  r.quantity = quantity;
  r.closed_form = "e = exp(-zeta pi / sqrt(1 - zeta^2)), zeta from the dashpot";
  r.dt_ratio = ratio;
  r.dt = 1e-3 * ratio;
  r.expected = 0.5;
  r.measured = 0.5 * (1 + error);
  r.error = error;
  r.wall_s = 0.25;
  r.expected_order = order;
  r.order_note = order ? "first order from the lagged dashpot" : "";
  return r;
}

std::vector<AnalyticResult> results() {
  return {result("restitution", 1, 0.01, 4e-3), result("restitution", 1, 0.1, 4e-2), result("stack", 0, 0.01, 0.0),
          result("stack", 0, 0.1, 0.0), result("drag", 1, 0.01, 1e-4), result("drag", 1, 0.1, NAN)};
}

TEST(AnalyticReport, TheCsvHasARowPerResultWithQuotedTextAndNan) {
  const std::string csv = analytic_csv(results());
  EXPECT_EQ(csv.rfind("# debrisbox " + std::string(kVersion) + ", debrisbox verify: the analytic cases", 0), 0u);
  EXPECT_CONTAINS(csv, "\nscheme,case,quantity,closed_form,dt_ratio,dt_s,expected,measured,error,wall_time_s\n");
  EXPECT_CONTAINS(csv, "\nlagged,impact,restitution,\"e = exp(-zeta pi / sqrt(1 - zeta^2)), zeta from the dashpot\",0.01,1e-05,"
                       "0.5,0.502,0.004,0.25\n");
  EXPECT_CONTAINS(csv, ",0.1,0.0001,0.5,nan,nan,0.25\n") << "drag at 0.1: no error";
}

TEST(AnalyticReport, TheOrderCsvSaysNanWhereNoOrderWasFitted) {
  const std::string csv = analytic_order_csv(observed_orders(results()));
  EXPECT_CONTAINS(csv, "\nscheme,quantity,expected_order,observed_order,points_used,points_at_rounding_level,note\n");
  EXPECT_CONTAINS(csv, "\nlagged,restitution,1,1.0000,2,0,first order from the lagged dashpot\n");
  EXPECT_CONTAINS(csv, "\nlagged,stack,0,nan,0,2,\n");
  EXPECT_CONTAINS(csv, "\nlagged,drag,1,nan,1,1,first order from the lagged dashpot\n");
}

TEST(AnalyticReport, ThePlotHasALinePerQuantityWithAnErrorAndBothReferenceSlopes) {
  const std::string body = analytic_error_plot(results());
  EXPECT_CONTAINS(body, "$q1 << EOD\n# dt/dt_c, error\n0.01,0.004\n0.1,0.04\nEOD\n");
  EXPECT_CONTAINS(body, "$q2 << EOD\n# dt/dt_c, error\n0.01,0.0001\nEOD\n") << "drag; the stack has no error to show";
  EXPECT_EQ(body.find("$q3"), std::string::npos);
  EXPECT_CONTAINS(body, "set xrange [" + gnuplot::number(0.01 / 1.15) + ":" + gnuplot::number(0.1 * 1.15) + "]\n");
  // Through the geometric mean of the converging quantities' errors at the finest step: sqrt(4e-3 x 1e-4).
  EXPECT_CONTAINS(body, "x0 = 0.01\ny0 = " + gnuplot::number(std::sqrt(4e-3 * 1e-4)) + "\n");
  EXPECT_CONTAINS(body, "title 'slope 1'");
  EXPECT_CONTAINS(body, "title 'slope 2'");
}

TEST(AnalyticReport, TheTablesNameEveryQuantity) {
  const std::string table = analytic_table(results());
  EXPECT_EQ(table.rfind("scheme     quantity     dt/dt_c      expected      measured     error   wall s\n", 0), 0u) << table;
  EXPECT_CONTAINS(table, "\nlagged     restitution     0.01           0.5         0.502  4.00e-03    0.250\n");
  const std::string orders = order_table(observed_orders(results()));
  EXPECT_CONTAINS(orders, "\nlagged     restitution         1      1.00  2 of 2\n    first order from the lagged dashpot\n");
  EXPECT_CONTAINS(orders, "\nlagged     stack            none         -  0 of 2 (2 at rounding level)\n");
}

TEST(AnalyticReport, TheFilesAreWrittenAndAMissingGnuplotCostsOnlyThePlot) {
  test_support::TempDir dir("analytic_report");
  std::ostringstream warnings;
  const AnalyticFiles files = write_analytic_report(dir.path(), results(), warnings);
  EXPECT_EQ(read_text(files.csv), analytic_csv(results()));
  EXPECT_EQ(read_text(files.order_csv), analytic_order_csv(observed_orders(results())));
  EXPECT_EQ(files.plot, dir / "plots" / "analytic_error.png");
  EXPECT_EQ(warnings.str(), "");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", dir.path().c_str(), 1);  // a folder without gnuplot
  std::ostringstream missing;
  const AnalyticFiles without = write_analytic_report(dir / "again", results(), missing);
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(without.plot.empty());
  EXPECT_EQ(missing.str().rfind("warning: no analytic plot: ", 0), 0u) << missing.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "again" / "analytic.csv"));
}

}  // namespace
}  // namespace debrisbox
