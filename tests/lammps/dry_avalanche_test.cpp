// The paper's dry avalanche (scenes/dry_avalanche.json) exports and runs under lmp. Its compaction is cut to
// 0.5 s (and its early stop removed) so that the prerequisite takes a second, and the avalanche to 0.1 s: the
// test is that the deck runs, not the flow. Its rough bed polyline has no exact LAMMPS counterpart, so the
// export must state the row of fixed disks that replaces it, in its output and in the deck's header.
#include "lammps_fixture.h"

namespace debrisbox::testing {
namespace {

TEST(LammpsDryAvalanche, ExportsWithItsBedStatedAndRuns) {
  ScratchDir dir("dry");
  const std::string scene = std::string(DEBRISBOX_SOURCE_DIR) + "/scenes/dry_avalanche.json";
  const CliResult e = run_cli(dir, "export lammps '" + scene + "' -o deck --cache cache --set compaction:/time/end=0.5 "
                                   "--set compaction:/stop=null --set /time/end=0.1 --set /output/checkpoints=[]");
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_NE(e.out.find("wall \"slope\""), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("fixed disks of radius"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("lmp -in in.debrisbox"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("mpirun -np N lmp -in in.debrisbox"), std::string::npos) << e.out;
  const std::string deck = slurp(dir / "deck/in.debrisbox");
  EXPECT_NE(deck.find("#  - wall \"slope\""), std::string::npos) << "the approximation belongs in the deck's header";
  ASSERT_EQ(run_lmp(dir / "deck"), 0) << slurp(dir / "deck/lmp.out");
  const LammpsSeries s = read_lammps_series(dir / "deck/series.lammps.txt");
  ASSERT_FALSE(s.count.empty());
  EXPECT_EQ(s.count.back(), 1005.0);
  EXPECT_GT(s.mean_speed.back(), s.mean_speed.front()) << "released on the slope, the assembly speeds up";
}

}  // namespace
}  // namespace debrisbox::testing
