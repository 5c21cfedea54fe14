// A heap settled by LAMMPS flows in debrisbox: lmp settles 80 disks in a box of fixed disks (the exported deck of
// a debrisbox scene) and writes its dump; a debrisbox scene loads it with particles.from_file (lammps_dump, the
// frozen types fixed, overlaps accepted), holds exactly the dump's disks, and run tilted by 30 degrees (more than
// the disks' angle of repose, tan 30 = 0.58 > mu = 0.5) it flows and exits 0.
#include <cmath>

#include "lammps_fixture.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"

namespace debrisbox::testing {
namespace {

std::string fixed_box() {
  std::string list;
  for (int k = 0; k <= 30; ++k) list += R"({"position": [)" + std::to_string(0.2 * k) + R"(, 0], "radius": 0.1, "fixed": true}, )";
  for (int k = 1; k <= 6; ++k) {
    list += R"({"position": [0, )" + std::to_string(0.2 * k) + R"(], "radius": 0.1, "fixed": true}, )";
    list += R"({"position": [6, )" + std::to_string(0.2 * k) + R"(], "radius": 0.1, "fixed": true}, )";
  }
  list.resize(list.size() - 2);
  return list;
}

constexpr const char* kLaw = R"("contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 3000, "eta_s": 1500}})";

TEST(LammpsHeap, SettledByLammpsLoadsAndFlowsInDebrisbox) {
  ScratchDir dir("heap");
  spit(dir / "settle.json", R"({"name": "settle", "material": {"density": 2500},
    "particles": {"list": [)" + fixed_box() + R"(], "generator": {"region": {"min": [0.15, 0.15], "max": [5.85, 1.2]},
      "count": 80, "median_radius": 0.07, "sigma": 0.2, "min_radius": 0.05, "max_radius": 0.09, "seed": 4}},
    )" + kLaw + R"(, "time": {"dt": 2e-4, "end": 2.5, "output_interval": 0.1}})");
  export_and_run_lmp(dir, "settle.json", "deck");
  // The box's disks are the frozen types of the deck (mobile 1, fixed 2, wall disks 3 in a scene without materials).
  const std::set<std::int64_t> fixed{2, 3};
  const std::vector<StateDisk> dump = read_dump(dir / "deck/final.dump", fixed);
  ASSERT_EQ(dump.size(), 31u + 12u + 80u);
  const LammpsSeries settled = read_lammps_series(dir / "deck/series.lammps.txt");
  ASSERT_FALSE(settled.ke.empty());
  EXPECT_LT(settled.max_speed.back(), 0.05) << "LAMMPS's heap has not settled";

  spit(dir / "flow.json", R"({"name": "flow", "gravity": [4.905, -8.495709], "material": {"density": 2500},
    "particles": {"from_file": {"file": "deck/final.dump", "format": "lammps_dump", "fixed_types": [2, 3]},
                  "overlaps": "accept"},
    )" + std::string(kLaw) + R"(, "time": {"dt": 2e-4, "end": 1.0, "output_interval": 0.05}})");
  const Scene scene = load_scene((dir / "flow.json").string());
  const ParticleState loaded = initial_state(scene);
  ASSERT_EQ(loaded.size(), dump.size());
  for (std::size_t k = 0; k < dump.size(); ++k) {
    EXPECT_EQ(loaded.x[k], dump[k].x) << k;
    EXPECT_EQ(loaded.y[k], dump[k].y) << k;
    EXPECT_EQ(loaded.radius[k], dump[k].radius) << k;
    EXPECT_EQ(loaded.vx[k], dump[k].vx) << k;
    EXPECT_EQ(loaded.vy[k], dump[k].vy) << k;
    EXPECT_EQ(loaded.omega[k], dump[k].omega) << k;
    EXPECT_EQ(loaded.fixed[k] != 0, dump[k].fixed) << k;
  }
  const CliResult r = run_cli(dir, "flow.json -o run -q --no-render");
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable series = read_csv_table(dir / "run/series.csv");
  double fastest = 0.0;
  for (double v : series.values("mean_speed_m_per_s")) fastest = std::max(fastest, v);
  std::printf("heap: LAMMPS settled to max speed %.3g m/s; tilted in debrisbox its mean speed reaches %.3g m/s\n",
              settled.max_speed.back(), fastest);
  EXPECT_GT(fastest, 0.1) << "the tilted heap should flow";
}

}  // namespace
}  // namespace debrisbox::testing
