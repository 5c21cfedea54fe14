// A short dense flow: 250 disks released on a 30-degree slope (slope frame: gravity tilted) over a bed of
// fixed disks with a back column of fixed disks, the same fixed disks in both codes, so that LAMMPS and
// debrisbox model exactly the same thing. The mean speed and the kinetic energy over 1.5 s agree within k times
// the spread debrisbox shows over generator seeds.
//
// Why a seed spread: a dense flow is chaotic, and the two codes differ in round-off and in the tangential law's
// known differences (lever r against r - d/2, the spring after a slip: docs/lammps.md), so after a few hundred
// contacts their assemblies are two realisations of one flow, as two seeds are. Two independent realisations
// differ by sqrt(2) sigma in RMS; sigma estimated from 5 seeds can be low by up to ~2 at the 5 % level
// (chi with 4 degrees of freedom): k = 3 on the RMS over the output times covers both, and stays well below
// the difference a wrong law makes (a doubled mu or a lost dashpot moves the speed by several sigma).
#include <cmath>

#include "lammps_fixture.h"

namespace debrisbox::testing {
namespace {

std::string flow_scene() {
  std::string list;
  for (int k = 0; k <= 60; ++k) {  // the bed, y = 0, x = -0.2 .. 11.8
    list += R"({"position": [)" + std::to_string(-0.2 + 0.2 * k) + R"(, 0], "radius": 0.1, "fixed": true}, )";
  }
  for (int k = 1; k <= 12; ++k) {  // the back column, x = -0.2
    list += R"({"position": [-0.2, )" + std::to_string(0.2 * k) + R"(], "radius": 0.1, "fixed": true}, )";
  }
  list.resize(list.size() - 2);
  return R"({"name": "flow", "gravity": [4.905, -8.495709], "material": {"density": 2500},
    "particles": {"list": [)" + list + R"(],
      "generator": {"region": {"min": [0.05, 0.2], "max": [5.0, 2.5]}, "count": 250, "median_radius": 0.06,
                    "sigma": 0.2, "min_radius": 0.04, "max_radius": 0.09, "seed": 1}},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.3}},
    "time": {"dt": 2e-4, "end": 1.5, "output_interval": 0.05}})";
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

TEST(LammpsDenseFlow, MeanSpeedAndKineticEnergyWithinTheSeedSpread) {
  ScratchDir dir("flow");
  spit(dir / "flow.json", flow_scene());
  export_and_run_lmp(dir, "flow.json", "deck");
  const LammpsSeries l = read_lammps_series(dir / "deck/series.lammps.txt");
  constexpr int kSeeds = 5;
  std::vector<CsvTable> runs;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const std::string run = "run" + std::to_string(seed);
    const CliResult r = run_cli(dir, "flow.json -o " + run + " -q --no-render --set /particles/generator/seed=" +
                                         std::to_string(seed));
    ASSERT_EQ(r.status, 0) << r.err;
    runs.push_back(read_csv_table(dir / (run + "/series.csv")));
  }
  for (const char* column : {"mean_speed_m_per_s", "kinetic_energy_J_per_m"}) {
    const std::vector<double> t = runs[0].values("time_s");
    std::vector<double> diff, spread;
    double final_l = 0, final_d = 0;
    for (std::size_t row = 0; row < t.size(); ++row) {
      std::size_t k = 0;
      while (k < l.time.size() && std::abs(l.time[k] - t[row]) > 1e-3) ++k;
      ASSERT_LT(k, l.time.size()) << "no LAMMPS row at t = " << t[row];
      const double lv = std::string(column) == "mean_speed_m_per_s" ? l.mean_speed[k] : l.ke[k];
      double mean = 0, var = 0;
      for (const CsvTable& r : runs) mean += r.values(column)[row] / kSeeds;
      for (const CsvTable& r : runs) var += std::pow(r.values(column)[row] - mean, 2) / (kSeeds - 1);
      diff.push_back(lv - runs[0].values(column)[row]);
      spread.push_back(std::sqrt(var));
      final_l = lv;
      final_d = runs[0].values(column)[row];
    }
    const double k = 3.0;
    std::printf("%s: RMS LAMMPS - debrisbox %.4g, RMS seed spread %.4g (ratio %.3f, k = %.0f); at %.2f s LAMMPS %.5g, "
                "debrisbox %.5g\n",
                column, rms(diff), rms(spread), rms(diff) / rms(spread), k, t.back(), final_l, final_d);
    EXPECT_LE(rms(diff), k * rms(spread)) << column;
    EXPECT_GT(final_d, 0.1 * rms(spread)) << column << ": the flow should be moving";
  }
  EXPECT_EQ(l.count.back(), 250.0);
}

}  // namespace
}  // namespace debrisbox::testing
