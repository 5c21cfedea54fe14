// The state CSV of particles.from_file and `debrisbox export csv` (src/io/states/state_csv.h): good files, the
// round trip bit for bit, and every error with the file, its line and its column.
#include "io/states/state_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/scene_error.h"

namespace debrisbox {
namespace {

// The message of the SceneError that `f` throws ("" when it throws none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string csv_error(const std::string& text) {
  return error_of([&] { parse_state_csv(text, "heap.csv"); });
}

const char* const kHeader = "id,x,y,r,vx,vy,omega,fixed\n";

TEST(StateCsv, ReadsRowsSortedByIdSkippingProvenanceAndBlankLines) {
  const std::string text = std::string("# debrisbox 0.3, scene a, time 1 s\n") + kHeader +
                           "3,1.5,2.5,0.25,1,-2,0.5,0\r\n\n# a comment between rows\n1,-1e-3,0,1e-3,0,0,0,1\n";
  const std::vector<StateDisk> d = parse_state_csv(text, "heap.csv");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].id, 1);
  EXPECT_EQ(d[0].line, 6u);
  EXPECT_TRUE(d[0].fixed);
  EXPECT_EQ(d[0].x, -1e-3);
  EXPECT_EQ(d[1].id, 3);
  EXPECT_EQ(d[1].line, 3u);
  EXPECT_EQ(d[1].radius, 0.25);
  EXPECT_EQ(d[1].vy, -2.0);
  EXPECT_EQ(d[1].omega, 0.5);
  EXPECT_FALSE(d[1].fixed);
}

TEST(StateCsv, ColumnsInAnyOrderAndOthersIgnored) {
  const auto d = parse_state_csv("fixed,r,material,omega,vy,vx,y,x,id\n0,0.5,rock,1,2,3,4,5,7\n", "heap.csv");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].x, 5.0);
  EXPECT_EQ(d[0].y, 4.0);
  EXPECT_EQ(d[0].vx, 3.0);
  EXPECT_EQ(d[0].radius, 0.5);
  EXPECT_EQ(d[0].id, 7);
}

TEST(StateCsv, EveryErrorNamesTheFileLineAndColumn) {
  const std::string h = kHeader;
  EXPECT_EQ(csv_error(h + "0,0,0,0.5,0,0,0,0\n0,1,0,abc,0,0,0,0\n"),
            "heap.csv: line 3, column \"r\": expected a number > 0 (m), found \"abc\"");
  EXPECT_EQ(csv_error(h + "0,0,0,-1,0,0,0,0\n"), "heap.csv: line 2, column \"r\": expected a number > 0 (m), found \"-1\"");
  EXPECT_EQ(csv_error(h + "0,0,1x,0.5,0,0,0,0\n"), "heap.csv: line 2, column \"y\": expected a finite number, found \"1x\"");
  EXPECT_EQ(csv_error(h + "0,0,0,0.5,nan,0,0,0\n"), "heap.csv: line 2, column \"vx\": expected a finite number, found \"nan\"");
  EXPECT_EQ(csv_error(h + "0,0,0,0.5,0,0,,0\n"), "heap.csv: line 2, column \"omega\": expected a finite number, found \"\"");
  EXPECT_EQ(csv_error(h + "0,0,0,0.5,0,0,0,2\n"), "heap.csv: line 2, column \"fixed\": expected 0 (mobile) or 1 (fixed), found \"2\"");
  EXPECT_EQ(csv_error(h + "1.5,0,0,0.5,0,0,0,0\n"), "heap.csv: line 2, column \"id\": expected an integer >= 0, found \"1.5\"");
  EXPECT_EQ(csv_error(h + "-1,0,0,0.5,0,0,0,0\n"), "heap.csv: line 2, column \"id\": expected an integer >= 0, found \"-1\"");
  EXPECT_EQ(csv_error(h + "4,0,0,0.5,0,0,0,0\n4,2,0,0.5,0,0,0,0\n"),
            "heap.csv: line 3, column \"id\": expected an id no other disk of the file has, found 4 (already the id at "
            "line 2)");
  EXPECT_EQ(csv_error(h + "0,0,0,0.5,0,0,0\n"), "heap.csv: line 2: expected 8 cells (one per column of the header), found 7 cells");
  EXPECT_EQ(csv_error("# only\nid,x,y,radius,vx,vy\n0,0,0,0.5,0,0\n"),
            "heap.csv: line 2 (the header): expected a header naming the columns id, x, y, r, vx, vy, omega, fixed, "
            "found no column \"r\", \"omega\", \"fixed\" in \"id,x,y,radius,vx,vy\"");
  EXPECT_EQ(csv_error("# nothing\n\n"), "heap.csv: /: expected a header line id,x,y,r,vx,vy,omega,fixed, found no header");
  EXPECT_EQ(csv_error(h), "heap.csv: /: expected at least one disk after the header, found no disk");
}

TEST(StateCsv, FormatWritesAliveDisksThatReadBackBitForBit) {
  Checkpoint c;
  c.x = {0.1, 1.0 / 3.0, -2.5e-300};
  c.y = {0.2, std::nextafter(1.0, 2.0), 5e-324};
  c.vx = {-0.0, 1e-17, 3.0};
  c.vy = {0.0, -7.25, 1e300};
  c.omega = {0.0, 2.0 / 7.0, -1.0};
  c.radius = {0.5, 0.1 + 0.2, 1e-6};
  c.angle = {0, 0, 0};
  c.fixed = {1, 0, 0};
  c.alive = {1, 0, 1};
  const std::string text = format_state_csv(c, "debrisbox test");
  EXPECT_EQ(text.rfind("# debrisbox test\nid,x,y,r,vx,vy,omega,fixed\n", 0), 0u) << text;
  const auto d = parse_state_csv(text, "state.csv");
  ASSERT_EQ(d.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t i = k == 0 ? 0 : 2;
    EXPECT_EQ(d[k].id, static_cast<std::int64_t>(i));
    EXPECT_EQ(d[k].x, c.x[i]);
    EXPECT_EQ(d[k].y, c.y[i]);
    EXPECT_EQ(d[k].radius, c.radius[i]);
    EXPECT_EQ(d[k].vx, c.vx[i]);
    EXPECT_EQ(std::signbit(d[k].vx), std::signbit(c.vx[i]));
    EXPECT_EQ(d[k].vy, c.vy[i]);
    EXPECT_EQ(d[k].omega, c.omega[i]);
    EXPECT_EQ(d[k].fixed, c.fixed[i] == 1);
  }
}

}  // namespace
}  // namespace debrisbox
