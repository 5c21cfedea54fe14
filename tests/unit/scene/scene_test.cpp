// What src/scene/scene.h computes besides its structs: the elements a wall edge splits into, and how messages name a
// listed disk (its list entry, or the line of the file it was read from).
#include "scene/scene.h"

#include <gtest/gtest.h>

namespace debrisbox {
namespace {

TEST(Scene, AnEdgeSplitsIntoEqualElementsNoLongerThanTheElementLength) {
  EXPECT_EQ(edge_elements(10.0, 1.0), 10.0);
  EXPECT_EQ(edge_elements(10.5, 1.0), 11.0);
  EXPECT_EQ(edge_elements(0.2, 1.0), 1.0) << "at least one";
  EXPECT_EQ(edge_elements(3.0 * (1.0 + 1e-12), 1.0), 3.0) << "rounding in the length does not add an element";
  EXPECT_EQ(edge_elements(2e9, 1e-3), 2e12) << "in double: no count overflows";
}

TEST(Scene, AListedDiskIsNamedByItsEntryOrByItsFilesLine) {
  ParticleSource p;
  p.list.resize(5);
  EXPECT_EQ(p.listed_disk(3), "/particles/list/3");
  ParticleFile f;
  f.from = "heap.csv";
  f.first = 2;
  f.lines = {4, 5, 9};
  p.file = f;
  EXPECT_EQ(p.listed_disk(1), "/particles/list/1") << "before the file's disks";
  EXPECT_EQ(p.listed_disk(2), "heap.csv line 4");
  EXPECT_EQ(p.listed_disk(4), "heap.csv line 9");
}

}  // namespace
}  // namespace debrisbox
