// The cells both state-file readers share (src/io/states/state_disk.h): a finite number, an integer up to 2^53,
// where an error points, and the sort by id that refuses a repeated id naming both lines.
#include "io/states/state_disk.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/scene_error.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using test_support::scene_error_of;

TEST(StateDisk, ACellIsAFiniteNumberSurroundingBlanksAllowed) {
  EXPECT_EQ(cell_number(" 2.5\t"), 2.5);
  EXPECT_EQ(cell_number("-1e-3\r"), -1e-3);
  EXPECT_EQ(cell_number("1e-310"), 1e-310) << "a subnormal number is that number";
  for (const char* bad : {"", "  ", "1.5x", "1 2", "inf", "nan", "1e400", "0x"}) {
    EXPECT_FALSE(cell_number(bad).has_value()) << "\"" << bad << "\"";
  }
}

TEST(StateDisk, ABadCellIsRefusedAtItsLineAndColumnShowingItCut) {
  EXPECT_EQ(cell_where(12, "vx"), "line 12, column \"vx\"");
  EXPECT_EQ(parse_cell_number(" 3 ", "heap.csv", 4, "x"), 3.0);
  const SceneError e = scene_error_of([] { parse_cell_number("abc", "heap.csv", 4, "x"); });
  EXPECT_EQ(e.file(), "heap.csv");
  EXPECT_EQ(e.json_path(), "line 4, column \"x\"");
  EXPECT_EQ(e.expected(), "a finite number");
  EXPECT_EQ(e.found(), "\"abc\"");
  const SceneError cut = scene_error_of([] { parse_cell_number(std::string(70, '7') + "q", "heap.csv", 4, "x"); });
  EXPECT_EQ(cut.found(), "\"" + std::string(60, '7') + "...\"");
}

TEST(StateDisk, AnIntegerIsIntegralAtLeastItsBoundAndAtMostTwoToThe53) {
  EXPECT_EQ(parse_cell_integer("7", 0, "f", 1, "id"), 7);
  EXPECT_EQ(parse_cell_integer("7.0", 0, "f", 1, "id"), 7) << "an integral number";
  EXPECT_EQ(parse_cell_integer("9007199254740992", 0, "f", 1, "id"), 9007199254740992);
  for (const char* bad : {"7.5", "-1", "9007199254740994"}) {
    const SceneError e = scene_error_of([&] { parse_cell_integer(bad, 0, "f", 2, "id"); });
    EXPECT_EQ(e.expected(), "an integer >= 0") << bad;
    EXPECT_EQ(e.json_path(), "line 2, column \"id\"") << bad;
  }
  EXPECT_EQ(scene_error_of([] { parse_cell_integer("0", 1, "f", 2, "type"); }).expected(), "an integer >= 1");
  EXPECT_EQ(scene_error_of([] { parse_cell_integer("one", 1, "f", 2, "type"); }).expected(), "a finite number");
}

StateDisk disk(std::int64_t id, std::size_t line) {
  StateDisk d;
  d.id = id;
  d.line = line;
  return d;
}

TEST(StateDisk, DisksAreSortedByIdAndARepeatedIdNamesBothLines) {
  std::vector<StateDisk> disks = {disk(5, 2), disk(1, 3), disk(3, 4)};
  sort_by_id(disks, "heap.csv", "id");
  ASSERT_EQ(disks.size(), 3u);
  EXPECT_EQ(disks[0].id, 1);
  EXPECT_EQ(disks[0].line, 3u);
  EXPECT_EQ(disks[2].id, 5);
  std::vector<StateDisk> twice = {disk(4, 9), disk(2, 3), disk(4, 6)};
  const SceneError e = scene_error_of([&] { sort_by_id(twice, "heap.csv", "id"); });
  EXPECT_EQ(e.json_path(), "line 9, column \"id\"") << "the later line";
  EXPECT_EQ(e.expected(), "an id no other disk of the file has");
  EXPECT_EQ(e.found(), "4 (already the id at line 6)");
}

}  // namespace
}  // namespace debrisbox
