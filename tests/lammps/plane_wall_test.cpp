// A disk thrown at a floor that is one straight edge across the box: the exporter makes it a `region plane`
// under `fix wall/gran/region` (exact geometry, no row of disks) with the particle_wall law from a restitution.
// The height and the normal rebound agree to round-off, 1e-9 (restitution_test.cpp says why; in flight LAMMPS's
// velocity is a half kick g dt/2 ahead of debrisbox's half-step one). The tangential one meets the
// law's stated differences while the contact slips (lever r against r - d/2, with d/(2r) up to 4 % at this
// impact's largest overlap v sqrt(m/kn) = 0.044 m, and mostly the spring after a slip, which differs by eta_s vs / ks
// = 0.013 m against a capped spring of mu Fn / ks = 0.024 m): measured 0.037 of 0.5 m/s, so
// 0.05 m/s; a wrong mu (0.6 for 0.3) or a missing tangential dashpot moves it by more than 0.1.
#include <cmath>

#include "lammps_fixture.h"

namespace debrisbox::testing {
namespace {

constexpr const char* kDrop = R"({"name": "drop", "gravity": [0, -9.81], "material": {"density": 2500},
  "particles": {"list": [{"position": [0.0, 0.0], "radius": 0.5, "velocity": [0.5, -1.0]}]},
  "geometry": {"walls": [{"name": "floor", "points": [[-5, -1], [5, -1]], "solid_side": "right"}]},
  "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 100, "eta_s": 50},
              "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.3, "restitution": 0.5}},
  "integration": {"scheme": "lagged"}, "time": {"dt": 2e-5, "end": 0.6, "output_interval": 0.01}, "domain": {"min": [-5, -5], "max": [5, 5]}})";

TEST(LammpsPlaneWall, ExactPlaneNormalReboundAgrees) {
  ScratchDir dir("plane");
  spit(dir / "scene.json", kDrop);
  const CliResult e = run_cli(dir, "export lammps scene.json -o deck");
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(e.out.find("wall \"floor\""), std::string::npos) << "the floor is exact: no approximation\n" << e.out;
  EXPECT_NE(slurp(dir / "deck/in.debrisbox").find("region wall1 plane"), std::string::npos);
  ASSERT_EQ(run_lmp(dir / "deck"), 0) << slurp(dir / "deck/lmp.out");
  const std::vector<StateDisk> dump = read_dump(dir / "deck/final.dump");
  const CliResult r = run_cli(dir, "scene.json -o run -q --no-render");
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable state = debrisbox_final_state(dir, "run");
  ASSERT_EQ(dump.size(), 1u);
  ASSERT_EQ(state.rows.size(), 1u);
  const double vy = state.rows[0][state.index("vy")], vx = state.rows[0][state.index("vx")];
  EXPECT_NEAR(dump[0].y, state.rows[0][state.index("y")], 1e-9);
  // In flight LAMMPS's v(t) is debrisbox's v(t - dt/2) + g dt/2.
  EXPECT_NEAR(dump[0].vy, vy - 9.81 * 1e-5, 1e-9);
  EXPECT_NEAR(dump[0].vx, vx, 0.05);
  std::printf("plane floor: vy LAMMPS %.15g, debrisbox %.15g (difference %.3g); vx LAMMPS %.6g, debrisbox %.6g\n",
              dump[0].vy, vy, dump[0].vy - (vy - 9.81e-5), dump[0].vx, vx);
}

}  // namespace
}  // namespace debrisbox::testing
