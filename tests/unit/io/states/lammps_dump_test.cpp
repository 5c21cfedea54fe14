// One snapshot of a LAMMPS dump custom as particles.from_file reads it (src/io/states/lammps_dump.h): good files
// and every error with the file, its line and its column.
#include "io/states/lammps_dump.h"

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

// A dump as LAMMPS writes it with `units si`, `dimension 2`, atom_style sphere and
// `write_dump all custom heap.dump id type x y z radius vx vy vz omegax omegay omegaz` (atoms not sorted).
const char* const kDump =
    "ITEM: TIMESTEP\n"
    "12000\n"
    "ITEM: NUMBER OF ATOMS\n"
    "3\n"
    "ITEM: BOX BOUNDS pp ff pp\n"
    "0.0000000000000000e+00 1.0000000000000000e+01\n"
    "0.0000000000000000e+00 5.0000000000000000e+00\n"
    "-5.0000000000000000e-01 5.0000000000000000e-01\n"
    "ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz\n"
    "3 1 2.5 0.5 0 0.5 0.25 -0.125 0 0 0 1.5\n"
    "1 2 0.5 0.5 0 0.5 0 0 0 0 0 0\n"
    "2 1 1.5 0.5 0 0.5 1e-3 0 0 0 0 -2\n";

std::string dump_error(const std::string& text) {
  return error_of([&] { parse_lammps_dump(text, "heap.dump", {2}); });
}

TEST(LammpsDump, ReadsOneSnapshotSortedByIdWithFixedTypes) {
  const auto d = parse_lammps_dump(kDump, "heap.dump", {2});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].id, 1);
  EXPECT_TRUE(d[0].fixed);
  EXPECT_EQ(d[0].line, 11u);
  EXPECT_EQ(d[1].id, 2);
  EXPECT_FALSE(d[1].fixed);
  EXPECT_EQ(d[1].vx, 1e-3);
  EXPECT_EQ(d[1].omega, -2.0);
  EXPECT_EQ(d[2].id, 3);
  EXPECT_EQ(d[2].x, 2.5);
  EXPECT_EQ(d[2].radius, 0.5);
  EXPECT_EQ(d[2].vy, -0.125);
  EXPECT_EQ(d[2].omega, 1.5);
}

TEST(LammpsDump, SkipsOtherItemsAndTriclinicBoundsAndDefaultsVelocities) {
  const std::string text =
      "ITEM: UNITS\nsi\nITEM: TIME\n1.5\nITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n"
      "ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 10 0\n0 5 0\n-0.5 0.5 0\n"
      "ITEM: ATOMS id type mass x y radius\n7 1 3.1 4 5 0.25\n";
  const auto d = parse_lammps_dump(text, "heap.dump", {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].x, 4.0);
  EXPECT_EQ(d[0].y, 5.0);
  EXPECT_EQ(d[0].radius, 0.25);
  EXPECT_EQ(d[0].vx, 0.0);
  EXPECT_EQ(d[0].omega, 0.0);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(LammpsDump, EveryErrorNamesTheFileLineAndColumn) {
  EXPECT_EQ(dump_error(replaced(kDump, "ATOMS id type x y z radius", "ATOMS id x z")),
            "heap.dump: line 9: expected ATOMS columns including id, type, x, y and radius (vx, vy, omegaz optional), "
            "found no column type, y, radius");
  EXPECT_EQ(dump_error(replaced(kDump, "1 2 0.5 0.5 0 0.5", "1 2 0.5 0.5 0 abc")),
            "heap.dump: line 11, column \"radius\": expected a number > 0 (m), found \"abc\"");
  EXPECT_EQ(dump_error(replaced(kDump, "1 2 0.5 0.5", "1 2 0.5 0.5q")),
            "heap.dump: line 11, column \"y\": expected a finite number, found \"0.5q\"");
  EXPECT_EQ(dump_error(replaced(kDump, "0 0 0 1.5\n", "0 0 0 inf\n")),
            "heap.dump: line 10, column \"omegaz\": expected a finite number, found \"inf\"");
  EXPECT_EQ(dump_error(replaced(kDump, "1 2 0.5", "0 2 0.5")),
            "heap.dump: line 11, column \"id\": expected an integer >= 1, found \"0\"");
  EXPECT_EQ(dump_error(replaced(kDump, "1 2 0.5", "1 x 0.5")),
            "heap.dump: line 11, column \"type\": expected a finite number, found \"x\"");
  EXPECT_EQ(dump_error(replaced(kDump, "1 2 0.5", "3 2 0.5")),
            "heap.dump: line 11, column \"id\": expected an id no other disk of the file has, found 3 (already the id "
            "at line 10)");
  EXPECT_EQ(dump_error(replaced(kDump, "1 2 0.5 0.5 0 0.5 0 0 0 0 0 0", "1 2 0.5 0.5 0 0.5 0 0 0 0 0")),
            "heap.dump: line 11: expected 12 values (one per ATOMS column), found 11 values");
  EXPECT_EQ(dump_error(replaced(kDump, "ATOMS\n3\n", "ATOMS\n4\n")),
            "heap.dump: line 13: expected 4 atom rows (NUMBER OF ATOMS), found the end of the file after 3");
  EXPECT_EQ(dump_error(replaced(kDump, "ATOMS\n3\n", "ATOMS\nthree\n")),
            "heap.dump: line 4, column \"NUMBER OF ATOMS\": expected a finite number, found \"three\"");
  EXPECT_EQ(dump_error(std::string(kDump) + kDump),
            "heap.dump: line 13: expected the end of the file after the 3 atoms (one snapshot: write it with "
            "write_dump, or cut the others out), found \"ITEM: TIMESTEP\"");
  EXPECT_EQ(dump_error(replaced(kDump, "ITEM: TIMESTEP\n", "TIMESTEP\n")),
            "heap.dump: line 1: expected an \"ITEM: ...\" line of a LAMMPS dump, found \"TIMESTEP\"");
  EXPECT_EQ(dump_error(replaced(kDump, "ITEM: NUMBER OF ATOMS\n3\n", "")),
            "heap.dump: line 7: expected an \"ITEM: NUMBER OF ATOMS\" section before the atoms, found none");
  EXPECT_EQ(dump_error("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n"),
            "heap.dump: line 5: expected the value lines of \"ITEM: BOX BOUNDS pp pp pp\", found the end of the file");
  EXPECT_EQ(dump_error("ITEM: TIMESTEP\n0\n"),
            "heap.dump: line 3: expected an \"ITEM: ATOMS id type x y ...\" section, found the end of the file");
}

}  // namespace
}  // namespace debrisbox
