// Two disks head-on, and a disk on a fixed disk: the rebound velocities of LAMMPS and debrisbox on the same
// exported scene.
//
// Tolerance: both integrators evaluate the force at x(t) with the half-step velocity v(t - dt/2) (debrisbox's
// leapfrog, LAMMPS's velocity Verlet between its two half kicks), so with the exporter's v(0) = v(-dt/2) + g dt/2
// they step the same positions and half-step velocities; what is left is round-off (LAMMPS adds the kick in two
// halves), a few 1e-16 per step relative, over ~5000 steps of contact: 1e-9 m/s is three orders above it and six
// below the O(dt) error of either (|v| dt / (contact duration) ~ 1e-3). The analytic clipped restitution
// (model/contact_law.h) is met to that O(dt) error, 2e-3. That is debrisbox's lagged scheme, which these scenes ask
// for (integration.scheme); under its default semi-implicit one the same debrisbox run (rerun without it) meets the
// clipped restitution to second order: at least ten times closer than LAMMPS (measured below).
#include <cmath>

#include "lammps_fixture.h"
#include "model/contact_law.h"

namespace debrisbox::testing {
namespace {

std::string head_on_scene(const std::string& damping, bool second_fixed) {
  const std::string second = second_fixed ? R"({"position": [0.6, 0.0], "radius": 0.5, "fixed": true})"
                                          : R"({"position": [0.6, 0.0], "radius": 0.5, "velocity": [-1.0, 0.0]})";
  return R"({"name": "head_on", "gravity": [0, 0], "material": {"density": 2500},
    "particles": {"list": [{"position": [-0.6, 0.0], "radius": 0.5, "velocity": [1.0, 0.0]}, )" + second + R"(]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, )" + damping + R"(}},
    "integration": {"scheme": "lagged"}, "time": {"dt": 2e-5, "end": 0.4, "output_interval": 0.01}, "domain": {"min": [-5, -5], "max": [5, 5]}})";
}

struct Rebound {
  double lammps = 0.0, debrisbox = 0.0;
};

// The first disk's velocity after the collision, by each code.
Rebound rebound(const std::string& name, const std::string& scene) {
  ScratchDir dir(name);
  spit(dir / "scene.json", scene);
  export_and_run_lmp(dir, "scene.json", "deck");
  const std::vector<StateDisk> dump = read_dump(dir / "deck/final.dump");
  EXPECT_GE(dump.size(), 1u);
  const CliResult r = run_cli(dir, "scene.json -o run -q --no-render");
  EXPECT_EQ(r.status, 0) << r.err;
  const CsvTable state = debrisbox_final_state(dir, "run");
  Rebound b;
  if (!dump.empty()) b.lammps = dump[0].vx;
  if (!state.rows.empty()) b.debrisbox = state.rows[0][state.index("vx")];
  return b;
}

// The first disk's velocity after the collision under debrisbox's default scheme (the scene without its
// integration block).
double semi_implicit_rebound(const std::string& scene) {
  ScratchDir dir("semi");
  std::string text = scene;
  const std::string lagged = R"("integration": {"scheme": "lagged"}, )";
  text.erase(text.find(lagged), lagged.size());
  spit(dir / "scene.json", text);
  const CliResult r = run_cli(dir, "scene.json -o run -q --no-render");
  EXPECT_EQ(r.status, 0) << r.err;
  const CsvTable state = debrisbox_final_state(dir, "run");
  return state.rows.empty() ? NAN : state.rows[0][state.index("vx")];
}

void head_on_pair(double e) {
  const std::string scene = head_on_scene("\"restitution\": " + std::to_string(e), false);
  const Rebound b = rebound("pair", scene);
  EXPECT_NEAR(b.lammps, b.debrisbox, 1e-9) << "LAMMPS " << b.lammps << ", debrisbox " << b.debrisbox;
  EXPECT_NEAR(-b.debrisbox, clipped_restitution(e), 2e-3);
  const double semi = semi_implicit_rebound(scene);
  EXPECT_LT(std::abs(-semi - clipped_restitution(e)), 0.1 * std::abs(-b.lammps - clipped_restitution(e)))
      << "semi-implicit " << -semi << ", LAMMPS " << -b.lammps << ", clipped e " << clipped_restitution(e);
  std::printf("head-on pair, e = %.2f: semi-implicit debrisbox %.15g m/s, off the clipped e by %.3g (LAMMPS by %.3g)\n",
              e, semi, -semi - clipped_restitution(e), -b.lammps - clipped_restitution(e));
  std::printf("head-on pair, e = %.2f: LAMMPS %.15g, debrisbox %.15g m/s (difference %.3g), clipped e %.6g\n",
              e, b.lammps, b.debrisbox, b.lammps - b.debrisbox, clipped_restitution(e));
}

TEST(LammpsRestitution, HeadOnPairFromRestitution) { head_on_pair(0.5); }

// Below e = 0.08 the Tsuji slot holds an e' < 0 (interop/lammps_law.h): still the same dashpot.
TEST(LammpsRestitution, HeadOnPairFromALowRestitution) { head_on_pair(0.05); }

TEST(LammpsRestitution, DiskOnFixedDiskFromDashpots) {
  const Rebound b = rebound("fixed", head_on_scene(R"("eta_n": 2e4, "eta_s": 1e4)", true));
  EXPECT_NEAR(b.lammps, b.debrisbox, 1e-9) << "LAMMPS " << b.lammps << ", debrisbox " << b.debrisbox;
  // Against a fixed disk m_eff = m: zeta = eta_n / (2 sqrt(m kn)).
  const double m = 2500 * M_PI * 0.25, zeta = 2e4 / (2.0 * std::sqrt(m * 1e6));
  const double e = std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(-b.debrisbox, clipped_restitution(e), 2e-3);
  std::printf("disk on a fixed disk, eta_n = 2e4: LAMMPS %.15g, debrisbox %.15g m/s (difference %.3g), clipped e %.6g\n",
              b.lammps, b.debrisbox, b.lammps - b.debrisbox, clipped_restitution(e));
}

}  // namespace
}  // namespace debrisbox::testing
