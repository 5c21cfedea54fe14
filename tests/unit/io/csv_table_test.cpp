// Reading debrisbox's CSVs back (src/io/csv_table.h).
#include "io/csv_table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The message of the std::runtime_error that `f` throws ("" when it throws none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

class CsvTableTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("debrisbox_csv_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path dir_;
};

TEST_F(CsvTableTest, ReadsProvenanceHeaderAndRows) {
  const fs::path path = write("series.csv",
                              "# debrisbox 0.2.0, scene box (scenes/box.json, hash 0123)\n"
                              "# second line\n"
                              "time_s,front_m,alive\n"
                              "0,1.5,300\n"
                              "0.5,-2.25e-3,299\n");
  const CsvTable t = read_csv_table(path);
  EXPECT_EQ(t.path, path);
  EXPECT_EQ(t.provenance, (std::vector<std::string>{"# debrisbox 0.2.0, scene box (scenes/box.json, hash 0123)",
                                                    "# second line"}));
  EXPECT_EQ(t.columns, (std::vector<std::string>{"time_s", "front_m", "alive"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<double>{0.0, 1.5, 300.0}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{0.5, -2.25e-3, 299.0}));
  EXPECT_TRUE(t.has("front_m"));
  EXPECT_EQ(t.index("alive"), 2u);
  EXPECT_EQ(t.values("front_m"), (std::vector<double>{1.5, -2.25e-3}));
}

TEST_F(CsvTableTest, EmptyAndMissingCellsAreNaN) {
  // head_radii.csv leaves the last cell empty (a trailing comma) or out when a radius is missing.
  const CsvTable t = read_csv_table(write("head_radii.csv", "rank,radius_initial_m,radius_final_m\n"
                                                           "1,0.2,0.5\n"
                                                           "2,,0.4\n"
                                                           "3,0.3,\n"
                                                           "4,0.25\n"));
  ASSERT_EQ(t.rows.size(), 4u);
  for (const auto& row : t.rows) EXPECT_EQ(row.size(), 3u);
  EXPECT_TRUE(std::isnan(t.rows[1][1]));
  EXPECT_EQ(t.rows[1][2], 0.4);
  EXPECT_TRUE(std::isnan(t.rows[2][2]));
  EXPECT_TRUE(std::isnan(t.rows[3][2]));
  EXPECT_EQ(t.rows[3][1], 0.25);
}

TEST_F(CsvTableTest, BlankLinesAndCarriageReturnsAreIgnored) {
  const CsvTable t = parse_csv_table("# p\r\n\r\na,b\r\n1,2\r\n\n3,4\n", "crlf.csv");
  EXPECT_EQ(t.provenance, std::vector<std::string>{"# p"});
  EXPECT_EQ(t.columns, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1], (std::vector<double>{3.0, 4.0}));
}

TEST_F(CsvTableTest, AMalformedLineIsNamedByFileAndLine) {
  const fs::path path = write("passes_by_radius.csv", "# provenance\n"
                                                      "radius_lo_m,radius_hi_m,count\n"
                                                      "0.15,0.2,78\n"
                                                      "0.2,0.25,oops\n");
  EXPECT_EQ(error_of([&] { read_csv_table(path); }), path.string() + " line 4: 'oops' is not a number");
  // A number followed by anything else is not a number either; blank lines count as lines.
  EXPECT_EQ(error_of([] { parse_csv_table("a\n\n1.5m\n", "x.csv"); }), "x.csv line 3: '1.5m' is not a number");
  EXPECT_EQ(error_of([] { parse_csv_table("a,b,c\n1,2,3,4\n", "x.csv"); }),
            "x.csv line 2: 4 cells under a header of 3");
  EXPECT_EQ(error_of([] { parse_csv_table("# only provenance\n\n", "x.csv"); }), "x.csv has no header line");
}

TEST_F(CsvTableTest, AMissingColumnNamesTheFileTheColumnAndTheHeader) {
  const fs::path path = write("mean_velocity.csv", "time_s,mean_speed_m_per_s\n0,1\n");
  const CsvTable t = read_csv_table(path);
  EXPECT_FALSE(t.has("mean_flow_velocity_m_per_s"));
  const std::string expected =
      path.string() + " has no column 'mean_flow_velocity_m_per_s' (header: time_s,mean_speed_m_per_s)";
  EXPECT_EQ(error_of([&] { t.index("mean_flow_velocity_m_per_s"); }), expected);
  EXPECT_EQ(error_of([&] { t.values("mean_flow_velocity_m_per_s"); }), expected);
}

TEST_F(CsvTableTest, AnUnreadableFileIsNamed) {
  fs::create_directories(dir_ / "folder.csv");
  EXPECT_TRUE(contains(error_of([&] { read_csv_table(dir_ / "folder.csv"); }), "folder.csv"));
  EXPECT_TRUE(contains(error_of([&] { read_csv_table(dir_ / "missing.csv"); }), "missing.csv"));
  EXPECT_TRUE(contains(error_of([&] { read_csv_columns(dir_ / "missing.csv"); }), "missing.csv"));
}

TEST_F(CsvTableTest, ColumnsAloneDoNotReadTheRows) {
  const fs::path path = write("wall_dam.csv", "# p\n\ntime_s,normal_force_mean_N_per_m\nnot,numbers\n");
  EXPECT_EQ(read_csv_columns(path), (std::vector<std::string>{"time_s", "normal_force_mean_N_per_m"}));
  EXPECT_TRUE(read_csv_columns(write("empty.csv", "# p\n")).empty());
}

TEST(CsvLine, SplitsAtCommasKeepingEmptyCells) {
  EXPECT_EQ(split_csv_line("a,b"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(split_csv_line("a,,b"), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(split_csv_line("a,"), (std::vector<std::string>{"a", ""}));
  EXPECT_EQ(split_csv_line(""), std::vector<std::string>{});
  // Quoted cells as sweep.csv writes them (csv_cell): commas inside quotes, doubled quotes.
  EXPECT_EQ(split_csv_line(R"(1,"{""seed"":1,""d"":2}",x)"),
            (std::vector<std::string>{"1", R"({"seed":1,"d":2})", "x"}));
}

}  // namespace
}  // namespace debrisbox
