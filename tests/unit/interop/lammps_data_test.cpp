// The data file of an exported scene (src/interop/lammps_data.h): the atom types of each material row, and the
// text read_data takes (header, box, Atoms as id type diameter density x y 0, Velocities), every number exact.
#include "interop/lammps_data.h"

#include <gtest/gtest.h>

namespace debrisbox {
namespace {

TEST(LammpsTypes, MobileFixedAndWallTypesOfEachRow) {
  LammpsTypes t;
  t.rows = 3;  // none and two materials
  EXPECT_EQ(t.mobile(0), 1);
  EXPECT_EQ(t.mobile(2), 3);
  EXPECT_EQ(t.fixed(0), 4);
  EXPECT_EQ(t.fixed(2), 6);
  EXPECT_EQ(t.wall(1), 8);
  EXPECT_EQ(t.count(), 9);
  for (int type = 1; type <= t.count(); ++type) {
    EXPECT_EQ(t.row(type), static_cast<MaterialRow>((type - 1) % 3)) << type;
    EXPECT_EQ(t.is_wall(type), type >= 7) << type;
  }
}

TEST(LammpsData, TheTextHoldsTheBoxTheAtomsAndTheirVelocities) {
  LammpsAtom a;
  a.position = {1.5, -0.25};
  a.radius = 0.125;
  a.velocity = {2, -1};
  a.omega = 4;
  LammpsAtom b;
  b.position = {0.1, 0};
  b.radius = 0.5;
  b.type = 3;
  const std::string text = lammps_data_text({a, b}, 3, Domain{{-1, -2}, {10, 5.5}}, 2500, "# a title");
  EXPECT_EQ(text,
            "# a title\n\n"
            "2 atoms\n3 atom types\n\n"
            "-1 10 xlo xhi\n-2 5.5 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
            "Atoms # sphere\n\n"
            "1 1 0.25 2500 1.5 -0.25 0\n"
            "2 3 1 2500 0.10000000000000001 0 0\n"
            "\nVelocities\n\n"
            "1 2 -1 0 0 0 4\n"
            "2 0 0 0 0 0 0\n");
}

}  // namespace
}  // namespace debrisbox
