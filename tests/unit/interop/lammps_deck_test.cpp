// The input deck of an exported scene (src/interop/lammps_deck.h): the header comments, the data file and the
// disc masses, the frozen group and a group per material, one pair_coeff per pair of types, one wall fix per
// plane, gravity as magnitude and direction, the series and the run length, all numbers exact (%.17g).
#include "interop/lammps_deck.h"

#include <gtest/gtest.h>

#include <string>

#include "unit/support/expect.h"

namespace debrisbox {
namespace {

LammpsDeckSpec spec() {
  LammpsDeckSpec d;
  d.title = "debrisbox test export";
  d.comments = {"first comment", "second comment"};
  d.density = 2500;
  d.dt = 0.5;
  d.steps = 200;
  d.output_steps = 20;
  d.time_origin = 1.5;
  d.skin = 0.25;
  d.gravity = {3, -4};
  d.types.rows = 2;
  d.pair_coeffs = {"1 1 hooke A", "1 2 hooke B"};
  d.frozen_types = {3, 4, 5, 6};
  d.material_groups = {{"mobile_0", {1}}, {"mobile_1", {2}}};
  d.planes = {{LammpsPlane{"floor", {0, -1}, {0, 1}, 0}, "mobile_1", "hooke W"}};
  return d;
}

TEST(LammpsDeck, TheHeaderSaysWhatTheDeckIsAndHowToRunIt) {
  const std::string in = lammps_input_text(spec());
  EXPECT_EQ(in.rfind("# debrisbox test export\n# first comment\n# second comment\n# Run from this folder: ", 0), 0u);
  EXPECT_CONTAINS(in, "# -var steps N runs N steps instead of the scene's 200.\n");
}

TEST(LammpsDeck, TheSetupReadsTheDataWithDiscMassesAndGroupsTheTypes) {
  const std::string in = lammps_input_text(spec());
  EXPECT_CONTAINS(in, "units si\ndimension 2\natom_style sphere\nboundary f f p\nnewton off\n");
  EXPECT_CONTAINS(in, "read_data data.debrisbox\n");
  EXPECT_CONTAINS(in, "set group all density/disc 2500\n");
  EXPECT_CONTAINS(in, "group frozen type 3 4 5 6\ngroup mobile subtract all frozen\ngroup mobile_0 type 1\n"
                      "group mobile_1 type 2\n");
}

TEST(LammpsDeck, TheModelHasEveryPairCoeffEveryPlaneAndGravity) {
  const std::string in = lammps_input_text(spec());
  EXPECT_CONTAINS(in, "pair_style granular\npair_coeff 1 1 hooke A\npair_coeff 1 2 hooke B\n");
  EXPECT_CONTAINS(in, "neighbor 0.25 bin\nneigh_modify delay 0 every 1 check yes exclude group frozen frozen\n");
  EXPECT_CONTAINS(in, "region wall1 plane 0 -1 0 0 1 0 side in\n"
                      "fix wall1_mobile_1 mobile_1 wall/gran/region granular hooke W region wall1\n");
  EXPECT_CONTAINS(in, "fix gravity mobile gravity 5 vector 0.59999999999999998 -0.80000000000000004 0\n");
  LammpsDeckSpec weightless = spec();
  weightless.gravity = {0, 0};
  EXPECT_EQ(lammps_input_text(weightless).find("fix gravity"), std::string::npos);
}

TEST(LammpsDeck, TheRunWritesTheSeriesOnTheScenesClockAndTheFinalDump) {
  const std::string in = lammps_input_text(spec());
  EXPECT_CONTAINS(in, "variable time_s equal time+1.5\n");
  EXPECT_CONTAINS(in, "fix series all ave/time 1 1 20 v_time_s c_ke c_speed c_vmax c_vmean[1] c_vmean[2] "
                      "v_mobile_count file series.lammps.txt\nthermo 20\n");
  EXPECT_CONTAINS(in, "timestep 0.5\nvariable steps index 200\nrun ${steps}\n");
  EXPECT_CONTAINS(in, "(format lammps_dump, fixed_types 3 4 5 6)\nwrite_dump all custom final.dump id type x y radius "
                      "vx vy omegaz modify sort id format float %.17g\n");
}

}  // namespace
}  // namespace debrisbox
