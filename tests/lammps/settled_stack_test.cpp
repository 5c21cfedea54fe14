// A few disks settle under gravity on fixed disks: a column of three on one fixed disk, and one disk in the V of
// two fixed disks. LAMMPS and debrisbox on the same exported scene reach the same positions, and the column's
// overlaps are the static ones, n m g / kn for the contact carrying n disks.
//
// Tolerances: the disks start just apart or touching (no contact force at t = 0, so the exporter's start velocity
// makes both integrators step the same positions, restitution_test.cpp) and by symmetry nothing spins, so the
// tangential law's known differences (lever, slip history) do not act: the two codes differ by round-off,
// 1e-9 m is three orders above it. The dashpot's decay, eta_n / (2 m) = 10 /s over 8 s (the column's slowest mode decays slower), leaves
// far below 1e-6 of the first overlaps' 0.06 m: 1e-6 m is far above that residue and far below the overlaps (2 to 6 cm).
#include <cmath>

#include "lammps_fixture.h"

namespace debrisbox::testing {
namespace {

constexpr const char* kStack = R"({"name": "stack", "gravity": [0, -9.81], "material": {"density": 2500},
  "particles": {"list": [
    {"position": [0, 0], "radius": 0.5, "fixed": true},
    {"position": [0, 1.0], "radius": 0.5}, {"position": [0, 2.0], "radius": 0.5}, {"position": [0, 3.0], "radius": 0.5},
    {"position": [2.45, 0], "radius": 0.5, "fixed": true}, {"position": [3.55, 0], "radius": 0.5, "fixed": true},
    {"position": [3.0, 0.8471], "radius": 0.5}]},
  "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 4e4, "eta_s": 2e4}},
  "integration": {"scheme": "lagged"}, "time": {"dt": 1e-4, "end": 8.0, "output_interval": 0.1}, "domain": {"min": [-5, -5], "max": [8, 8]}})";

TEST(LammpsSettledStack, PositionsAgreeAndOverlapsAreStatic) {
  ScratchDir dir("stack");
  spit(dir / "scene.json", kStack);
  export_and_run_lmp(dir, "scene.json", "deck");
  const CliResult r = run_cli(dir, "scene.json -o run -q --no-render");
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable state = debrisbox_final_state(dir, "run");
  const std::vector<StateDisk> dump = read_dump(dir / "deck/final.dump");
  ASSERT_EQ(dump.size(), state.rows.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < dump.size(); ++k) {
    const double dx = dump[k].x - state.rows[k][state.index("x")], dy = dump[k].y - state.rows[k][state.index("y")];
    worst = std::max(worst, std::hypot(dx, dy));
    EXPECT_NEAR(dump[k].x, state.rows[k][state.index("x")], 1e-9) << "disk " << k;
    EXPECT_NEAR(dump[k].y, state.rows[k][state.index("y")], 1e-9) << "disk " << k;
  }
  const double mg = 2500 * M_PI * 0.25 * 9.81, kn = 1e6;
  const double y1 = 1.0 - 3 * mg / kn, y2 = y1 + 1.0 - 2 * mg / kn, y3 = y2 + 1.0 - mg / kn;
  const double want[3] = {y1, y2, y3};
  double analytic = 0.0;
  for (int k = 0; k < 3; ++k) {
    analytic = std::max(analytic, std::abs(dump[1 + k].y - want[k]));
    EXPECT_NEAR(dump[1 + k].y, want[k], 1e-6) << "LAMMPS, column disk " << k + 1;
    EXPECT_NEAR(state.rows[1 + k][state.index("y")], want[k], 1e-6) << "debrisbox, column disk " << k + 1;
  }
  std::printf("settled stack: largest LAMMPS-debrisbox position difference %.3g m, LAMMPS from n m g / kn %.3g m\n",
              worst, analytic);
}

}  // namespace
}  // namespace debrisbox::testing
