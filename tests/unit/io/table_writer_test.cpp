// The one CSV table writer (src/io/table_writer.h): headers from the declared columns, each column's number
// format, the NaN rule ("nan") and infinities, quoting of text cells, rows of the wrong width or kind
// refused, the growing text observers keep, and what io/csv_table reads back of it.
#include "io/table_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/csv_table.h"

namespace debrisbox {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The message of the exception of type E that `f` throws ("" when it throws none).
template <class E, class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const TableWriter& probe_table() {
  static const TableWriter table({number_column("time_s", "s", "%.6f"), number_column("force_N_per_m", "N/m", "%.9g"),
                                  integer_column("count"), text_column("case")});
  return table;
}

TEST(TableWriter, TheHeaderIsTheDeclaredNamesInOrder) {
  EXPECT_EQ(probe_table().header(), "time_s,force_N_per_m,count,case");
  ASSERT_EQ(probe_table().columns().size(), 4u);
  EXPECT_EQ(probe_table().columns()[1].unit, "N/m") << "the unit is kept beside the name, not written";
  EXPECT_EQ(probe_table().columns()[2].unit, "1") << "a count is dimensionless by default";
  // A name that holds a comma (a sweep's --set pointer with a list) is quoted like a text cell.
  const TableWriter sweep({text_column("run"), text_column("/gravity,x"), number_column("say \"v\"", "", "%g")});
  EXPECT_EQ(sweep.header(), "run,\"/gravity,x\",\"say \"\"v\"\"\"");
}

TEST(TableWriter, EachColumnWritesItsValuesThroughItsOwnFormat) {
  EXPECT_EQ(probe_table().row({0.25, 1234567.891234, 12, "pile"}), "0.250000,1234567.89,12,pile");
  const TableWriter t({number_column("r_m", "m", "%.4f"), number_column("x_m", "m", "%.17g"),
                       integer_column("seed"), integer_column("status"), integer_column("fixed")});
  EXPECT_EQ(t.row({0.30004, 0.1, std::numeric_limits<std::uint64_t>::max(), -3, true}),
            "0.3000,0.10000000000000001,18446744073709551615,-3,1");
  EXPECT_EQ(t.row({1.0, 2.0, std::size_t{0}, std::int64_t{7}, false}), "1.0000,2,0,7,0");
}

TEST(TableWriter, ANumberIsNeverCutShort) {
  const TableWriter t({number_column("huge", "1", "%.6f")});
  const std::string cell = t.row({1e300});
  EXPECT_EQ(cell.size(), 301u + 7u) << "301 digits, the point and six decimals";
  EXPECT_EQ(cell.substr(0, 4), "1000");
  EXPECT_EQ(cell.substr(cell.size() - 7), ".000000");
}

TEST(TableWriter, NaNIsNanAndInfinitiesAreSpelledAsPrintfDoes) {
  EXPECT_EQ(probe_table().row({kNaN, -kNaN, 3, "x"}), "nan,nan,3,x") << "one spelling for either sign of NaN";
  EXPECT_EQ(probe_table().row({kInf, -kInf, 3, "x"}), "inf,-inf,3,x");
}

TEST(TableWriter, AnEmptyCellCanBeGivenInAnyColumn) {
  EXPECT_EQ(probe_table().row({TableCell(), TableCell(), TableCell(), TableCell()}), ",,,");
  EXPECT_EQ(probe_table().row({1.0, 2.0, TableCell(), ""}), "1.000000,2,,");
}

TEST(TableWriter, TextIsQuotedOnlyWhenItMustBe) {
  EXPECT_EQ(csv_cell("0.3"), "0.3");
  EXPECT_EQ(csv_cell("[0,-9.81]"), "\"[0,-9.81]\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_cell("cr\rhere"), "\"cr\rhere\"");
  EXPECT_EQ(probe_table().row({0.0, 0.0, 0, "a,b"}), "0.000000,0,0,\"a,b\"");
}

TEST(TableWriter, ARowOfTheWrongWidthIsRefused) {
  const std::string fewer = error_of<std::logic_error>([] { probe_table().row({0.0, 1.0, 2}); });
  EXPECT_TRUE(contains(fewer, "a row of 3 cells under 4 columns")) << fewer;
  EXPECT_TRUE(contains(fewer, "time_s,force_N_per_m,count,case")) << "names the table by its header: " << fewer;
  const std::string more = error_of<std::logic_error>([] { probe_table().row({0.0, 1.0, 2, "x", "y"}); });
  EXPECT_TRUE(contains(more, "a row of 5 cells under 4 columns")) << more;
}

TEST(TableWriter, ACellOfTheWrongKindIsRefused) {
  // 2.5 given for the count: a column that would otherwise print "2.5" where readers expect an integer.
  const std::string number = error_of<std::logic_error>([] { probe_table().row({0.0, 1.0, 2.5, "x"}); });
  EXPECT_TRUE(contains(number, "column count holds an integer, given a number")) << number;
  const std::string integer = error_of<std::logic_error>([] { probe_table().row({0, 1.0, 2, "x"}); });
  EXPECT_TRUE(contains(integer, "column time_s holds a number, given an integer")) << integer;
  const std::string text = error_of<std::logic_error>([] { probe_table().row({0.0, "1", 2, "x"}); });
  EXPECT_TRUE(contains(text, "column force_N_per_m holds a number, given a text")) << text;
}

TEST(TableWriter, ATableNeedsColumnsAndNumbersAFormat) {
  EXPECT_TRUE(contains(error_of<std::logic_error>([] { TableWriter({}); }), "without columns"));
  const std::string no_format = error_of<std::logic_error>([] { TableWriter({number_column("v", "m/s", "")}); });
  EXPECT_TRUE(contains(no_format, "number column v without a printf format")) << no_format;
}

TEST(TableText, GrowsFromItsHeaderARowALine) {
  TableText t(probe_table());
  EXPECT_EQ(t.text(), "time_s,force_N_per_m,count,case\n");
  t.add({0.5, 10.0, 1, "a"});
  t.add({1.0, kNaN, 2, "b"});
  EXPECT_EQ(t.text(), "time_s,force_N_per_m,count,case\n0.500000,10,1,a\n1.000000,nan,2,b\n");
  EXPECT_THROW(t.add({1.0}), std::logic_error);
  EXPECT_EQ(t.text(), "time_s,force_N_per_m,count,case\n0.500000,10,1,a\n1.000000,nan,2,b\n") << "a refused row adds nothing";
}

TEST(TableText, RestoresTheTextItSavedAndRefusesAnotherTables) {
  TableText run(probe_table());
  run.add({0.5, 10.0, 1, "a"});
  TableText resumed(probe_table());
  resumed.restore(run.text());
  run.add({1.0, 20.0, 2, "b"});
  resumed.add({1.0, 20.0, 2, "b"});
  EXPECT_EQ(resumed.text(), run.text());
  TableText other(TableWriter({number_column("time_s", "s", "%.6f")}));
  const std::string error = error_of<std::runtime_error>([&] { other.restore(run.text()); });
  EXPECT_TRUE(contains(error, "starts with another header")) << error;
  EXPECT_EQ(other.text(), "time_s\n") << "left as it was";
}

TEST(TableWriter, CommentLinesCannotBeBrokenByALineBreak) {
  EXPECT_EQ(csv_comments({"debrisbox 0.6.0, scene a", "second"}), "# debrisbox 0.6.0, scene a\n# second\n");
  EXPECT_EQ(csv_comments({"scene \"two\nlines\"\r"}), "# scene \"two lines\" \n");
  EXPECT_EQ(csv_comments({}), "");
}

TEST(TableWriter, TextCellsSplitBackIntoTheirText) {
  const std::vector<std::string> texts = {"with, comma", "say \"hi\"", "two\nlines", "", "plain"};
  for (const std::string& text : texts) {
    const std::string line = probe_table().row({0.5, 2.0, 3, text});
    EXPECT_EQ(split_csv_line(line), (std::vector<std::string>{"0.500000", "2", "3", text})) << line;
  }
}

TEST(TableWriter, CsvTableReadsItsNumbersBackWithNaNForNanAndEmptyCells) {
  TableText t(TableWriter({number_column("time_s", "s", "%.6f"), number_column("force_N_per_m", "N/m", "%.9g"),
                           integer_column("count")}));
  t.add({0.5, 1.25e-7, 3});
  t.add({1.5, kNaN, 4});
  t.add({2.5, -kInf, TableCell()});
  const CsvTable back = parse_csv_table(csv_comments({"provenance"}) + t.text(), "probe.csv");
  EXPECT_EQ(back.provenance, (std::vector<std::string>{"# provenance"}));
  EXPECT_EQ(back.columns, (std::vector<std::string>{"time_s", "force_N_per_m", "count"}));
  ASSERT_EQ(back.rows.size(), 3u);
  EXPECT_EQ(back.rows[0], (std::vector<double>{0.5, 1.25e-7, 3.0}));
  EXPECT_EQ(back.rows[1][0], 1.5);
  EXPECT_TRUE(std::isnan(back.rows[1][1])) << "nan is read as NaN";
  EXPECT_EQ(back.rows[2][1], -kInf) << "an infinity is read back as one";
  EXPECT_TRUE(std::isnan(back.rows[2][2])) << "so is an empty cell";
}

}  // namespace
}  // namespace debrisbox
