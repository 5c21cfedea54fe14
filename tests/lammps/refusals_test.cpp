// What LAMMPS cannot express is refused: exit 2, the message naming the JSON path, and no deck written.
#include "lammps_fixture.h"

namespace debrisbox::testing {
namespace {

std::string scene_with(const std::string& law, const std::string& extra) {
  return R"({"name": "refused", "gravity": [0, -9.81],
    "particles": {"list": [{"position": [0, 1], "radius": 0.5}, {"position": [0, 0], "radius": 0.5, "fixed": true}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, )" + law + R"(}},
    "time": {"dt": 1e-4, "end": 0.1, "output_interval": 0.01})" + extra + "}";
}

void expect_refused(const std::string& name, const std::string& scene, const std::string& path) {
  ScratchDir dir(name);
  spit(dir / "scene.json", scene);
  const CliResult r = run_cli(dir, "export lammps scene.json -o deck");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("scene.json: " + path + ":"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "deck/in.debrisbox"));
}

TEST(LammpsRefusals, Water) {
  expect_refused("water", scene_with(R"("eta_n": 100, "eta_s": 50)",
                                     R"(, "water": {"density": 1000, "drag_coefficients": [{"cd": 0.7}]})"),
                 "/water");
}

TEST(LammpsRefusals, GlobalDamping) {
  expect_refused("damping", scene_with(R"("eta_n": 100, "eta_s": 50)", R"(, "damping": {"translational": 5})"),
                 "/damping");
}

TEST(LammpsRefusals, RollingResistance) {
  expect_refused("rolling", scene_with(R"("eta_n": 100, "eta_s": 50, "rolling_resistance": 0.1)", ""),
                 "/contact/particle_particle/rolling_resistance");
}

TEST(LammpsRefusals, RestitutionAboveTsujisRange) {
  expect_refused("restitution", scene_with(R"("restitution": 0.9999)", ""), "/contact/particle_particle/restitution");
}

TEST(LammpsRefusals, TangentialDashpotWithoutNormalOne) {
  expect_refused("eta_s", scene_with(R"("eta_n": 0, "eta_s": 50)", ""), "/contact/particle_particle/eta_s");
}

TEST(LammpsRefusals, ParticleWallClassNamedWhenItIsTheOneRefused) {
  expect_refused("wall", scene_with(R"("eta_n": 100, "eta_s": 50}, "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.9999)",
                                    R"(, "geometry": {"walls": [{"name": "floor", "points": [[-2, -1], [2, -1]]}]})"),
                 "/contact/particle_wall/restitution");
}

}  // namespace
}  // namespace debrisbox::testing
