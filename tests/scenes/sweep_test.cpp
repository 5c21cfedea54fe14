// `debrisbox sweep` as a user runs it: the grid's rows, seeds, failed runs, overrides of a prerequisite
// (and the cache keyed on them, for sweeps, runs and check), and what is refused before any run.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_fixture.h"
#include "io/csv_table.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;

const std::string kContact = R"("contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.05}})";
const std::string kBox = R"("geometry": {"walls": [{"name": "box", "points": [[0, 8], [0, 0], [6, 0], [6, 8]]}]})";

// 80 disks dropped into a small box for 0.3 s: a fraction of a second per run.
std::string small_box(const std::string& name = "small_box") {
  return R"({"name": ")" + name + R"(",
    "particles": {"generator": {"region": {"min": [0, 0], "max": [6, 5]}, "count": 80,
                  "median_radius": 0.25, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.4, "seed": 3}},
    )" + kBox + ", " + kContact + R"(,
    "time": {"dt": 2.5e-4, "end": 0.3, "output_interval": 0.05}})";
}

// Continues root.json's final state in the same box for another 0.2 s.
std::string continued_box() {
  return R"({"name": "child", "start": {"from": "root.json", "at": "end"}, )" + kBox + ", " + kContact + R"(,
    "time": {"dt": 2.5e-4, "end": 0.5, "output_interval": 0.05}})";
}

// sweep.csv read back: its '#' lines, header and cells (double-quoted cells as RFC 4180 has them).
struct SweepCsv {
  std::vector<std::string> comments, header;
  std::vector<std::vector<std::string>> rows;

  std::string at(std::size_t row, const std::string& column) const {
    const auto it = std::find(header.begin(), header.end(), column);
    if (it == header.end() || row >= rows.size()) return "<no " + column + ">";
    return rows[row][static_cast<std::size_t>(it - header.begin())];
  }
};

SweepCsv read_sweep_csv(const fs::path& file) {
  SweepCsv csv;
  std::istringstream in(slurp(file));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) == 0) {
      csv.comments.push_back(line.substr(2));
    } else if (csv.header.empty()) {
      csv.header = split_csv_line(line);
    } else {
      csv.rows.push_back(split_csv_line(line));
      EXPECT_EQ(csv.rows.back().size(), csv.header.size()) << line;
    }
  }
  return csv;
}

std::size_t count_files(const fs::path& dir, const std::string& extension) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) n += e.path().extension() == extension;
  return n;
}

// Cache folders of the scene `name` (name-HASH, not the checkpoint files beside them).
std::set<std::string> cache_entries(const fs::path& cache, const std::string& name) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(cache, ec)) {
    const std::string f = e.path().filename().string();
    if (e.is_directory() && f.rfind(name + "-", 0) == 0) out.insert(f);
  }
  return out;
}

TEST(Sweep, TwoByTwoGridGivesFourRowsWithTheirValuesAndPlots) {
  ScratchDir dir("sweep-grid");
  const std::string scene = testing::source_path("scenes/demos/settle_box.json");
  const auto r = run_cli(dir, "sweep '" + scene + "' --set /time/end=0.2,0.3 --set '/output/checkpoints=[]' "
                              "--set /contact/particle_particle/mu=0.1,0.3 --jobs 2 -o sw");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("4/4 runs done, 0 failed"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("sweep of settle_box: 4 runs"), std::string::npos) << r.out;
  const SweepCsv csv = read_sweep_csv(dir / "sw/sweep.csv");
  ASSERT_FALSE(csv.comments.empty());
  EXPECT_NE(csv.comments[0].find("debrisbox 0."), std::string::npos) << csv.comments[0];
  EXPECT_NE(csv.comments[0].find("sweep of scene settle_box"), std::string::npos) << csv.comments[0];
  ASSERT_EQ(csv.rows.size(), 4u);
  const char* ends[] = {"0.2", "0.2", "0.3", "0.3"};
  const char* mus[] = {"0.1", "0.3", "0.1", "0.3"};
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string folder = "run-00" + std::to_string(i);
    EXPECT_EQ(csv.at(i, "run"), folder);
    EXPECT_EQ(csv.at(i, "/time/end"), ends[i]);
    EXPECT_EQ(csv.at(i, "/contact/particle_particle/mu"), mus[i]);
    EXPECT_EQ(csv.at(i, "/output/checkpoints"), "[]");
    EXPECT_EQ(csv.at(i, "exit_status"), "0");
    EXPECT_EQ(csv.at(i, "seed"), "1");
    EXPECT_EQ(csv.at(i, "message"), "");
    EXPECT_GT(std::stod(csv.at(i, "wall_time_s")), 0.0);
    EXPECT_GT(std::stod(csv.at(i, "particle_steps_per_s")), 0.0);
    EXPECT_EQ(std::stod(csv.at(i, "time.to")), std::stod(ends[i]));
    const auto summary = nlohmann::json::parse(slurp(dir / "sw" / folder / "summary.json"));
    EXPECT_EQ(summary["settings"]["contact"]["particle_particle"]["mu"].get<double>(), std::stod(mus[i]));
    const double speed = summary["final"]["mean_speed"].get<double>();
    EXPECT_NEAR(std::stod(csv.at(i, "final.mean_speed")), speed, 1e-8 * speed) << "9 significant digits";
  }
  EXPECT_TRUE(fs::exists(dir / "sw/plots/final.mean_speed_vs_time_end.png"));
  EXPECT_TRUE(fs::exists(dir / "sw/plots/final.mean_speed_vs_contact_particle_particle_mu.png"));
  EXPECT_EQ(count_files(dir / "sw/plots", ".png"), count_files(dir / "sw/plots", ".gp"));
}

TEST(Sweep, SeedsVaryTheGeneratorSeedAndTheResults) {
  ScratchDir dir("sweep-seeds");
  spit(dir / "box.json", small_box());
  const auto r = run_cli(dir, "sweep box.json --seeds 2 -o sw");
  ASSERT_EQ(r.status, 0) << r.err;
  const SweepCsv csv = read_sweep_csv(dir / "sw/sweep.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.at(0, "seed"), "3") << "base: the scene's own seed";
  EXPECT_EQ(csv.at(1, "seed"), "4");
  EXPECT_NE(csv.at(0, "final.mean_speed"), csv.at(1, "final.mean_speed"));
  for (int i = 0; i < 2; ++i) {
    const auto summary = nlohmann::json::parse(slurp(dir / ("sw/run-00" + std::to_string(i)) / "summary.json"));
    EXPECT_EQ(summary["settings"]["particles"]["generator"]["seed"].get<int>(), 3 + i);
  }
  EXPECT_TRUE(fs::exists(dir / "sw/plots/final.mean_speed_vs_seed.png")) << "nothing swept: against the seed";
}

TEST(Sweep, AnImpossibleValueIsARowWithItsStatusAndTheSweepGoesOn) {
  ScratchDir dir("sweep-fail");
  spit(dir / "box.json", small_box());
  const auto r = run_cli(dir, "sweep box.json --set /time/dt=0.01,2.5e-4 --jobs 1 -o sw");
  EXPECT_EQ(r.status, 1) << "some run failed: " << r.err;
  EXPECT_NE(r.out.find("1 failed (run-000: exit 2)"), std::string::npos) << r.out;
  const SweepCsv csv = read_sweep_csv(dir / "sw/sweep.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.at(0, "exit_status"), "2");
  EXPECT_NE(csv.at(0, "message").find("/time/dt: expected a step <="), std::string::npos) << csv.at(0, "message");
  EXPECT_EQ(csv.at(0, "final.mean_speed"), "");
  EXPECT_EQ(csv.at(1, "exit_status"), "0");
  EXPECT_NE(csv.at(1, "final.mean_speed"), "");
  EXPECT_NE(slurp(dir / "sw/run-000/log.txt").find("error: "), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "sw/run-000/summary.json"));
}

TEST(Sweep, APrerequisiteOverrideReachesTheRootAndKeysItsCache) {
  ScratchDir dir("sweep-chain");
  spit(dir / "root.json", small_box("root"));
  spit(dir / "child.json", continued_box());
  const auto r = run_cli(dir, "sweep child.json --set root:/particles/generator/seed=5,6 --cache cache -o sw");
  ASSERT_EQ(r.status, 0) << r.err;
  const SweepCsv csv = read_sweep_csv(dir / "sw/sweep.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.at(0, "root:/particles/generator/seed"), "5");
  EXPECT_EQ(csv.at(0, "seed"), "5") << "the seed column is the root's";
  EXPECT_EQ(csv.at(1, "seed"), "6");
  EXPECT_NE(csv.at(0, "final.mean_speed"), csv.at(1, "final.mean_speed"));
  EXPECT_EQ(cache_entries(dir / "cache", "root").size(), 2u) << "one cached root per seed";

  // --seeds reaches the root of a chain too: seeds 3 (the file's) and 4, the first cached by no sweep yet.
  const auto s = run_cli(dir, "sweep child.json --seeds 2 --cache cache -o sw2");
  ASSERT_EQ(s.status, 0) << s.err;
  const SweepCsv seeds = read_sweep_csv(dir / "sw2/sweep.csv");
  ASSERT_EQ(seeds.rows.size(), 2u);
  EXPECT_EQ(seeds.at(0, "seed"), "3");
  EXPECT_EQ(seeds.at(1, "seed"), "4");
  EXPECT_NE(seeds.at(0, "final.mean_speed"), seeds.at(1, "final.mean_speed"));
  EXPECT_EQ(cache_entries(dir / "cache", "root").size(), 4u);
}

TEST(Sweep, APrerequisiteOverrideWorksForARunAndCheck) {
  ScratchDir dir("chain-set");
  spit(dir / "root.json", small_box("root"));
  spit(dir / "child.json", continued_box());
  const auto plain = run_cli(dir, "child.json --cache cache -o a");
  ASSERT_EQ(plain.status, 0) << plain.err;
  const auto seeded = run_cli(dir, "child.json --set root:/particles/generator/seed=9 --cache cache -o b");
  ASSERT_EQ(seeded.status, 0) << seeded.err;
  EXPECT_NE(seeded.err.find("running the prerequisite"), std::string::npos) << "not the stale state: " << seeded.err;
  EXPECT_EQ(cache_entries(dir / "cache", "root").size(), 2u);
  const auto again = run_cli(dir, "child.json --set root:/particles/generator/seed=9 --cache cache -o c");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("reusing the cached state of root"), std::string::npos) << again.err;
  const auto a = nlohmann::json::parse(slurp(dir / "a/summary.json"));
  const auto b = nlohmann::json::parse(slurp(dir / "b/summary.json"));
  const auto c = nlohmann::json::parse(slurp(dir / "c/summary.json"));
  EXPECT_NE(a["scene"]["hash"], b["scene"]["hash"]) << "the hash covers the overridden prerequisite";
  EXPECT_NE(a["final"]["mean_speed"], b["final"]["mean_speed"]);
  EXPECT_EQ(b["final"], c["final"]);

  const auto check = run_cli(dir, "check child.json --set root:/particles/generator/count=50");
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.out.find("particles: 50 "), std::string::npos) << check.out;
  const auto own = run_cli(dir, "check child.json --set child:/time/end=0.4");
  EXPECT_EQ(own.status, 0) << "the asked-for scene's own name is a prefix too: " << own.err;
  for (const std::string command : {"check child.json", "child.json --cache cache -o d"}) {
    const auto bad = run_cli(dir, command + " --set roo:/particles/generator/seed=1");
    EXPECT_EQ(bad.status, 2) << command;
    EXPECT_NE(bad.err.find("expected the name of a scene of the chain (child, root) before ':', found \"roo\""),
              std::string::npos)
        << bad.err;
  }
}

TEST(Sweep, BadInputIsRefusedBeforeAnyRun) {
  ScratchDir dir("sweep-refused");
  spit(dir / "box.json", small_box());
  spit(dir / "listed.json", R"({"particles": {"list": [{"position": [3, 1], "radius": 0.3}]}, )" + kBox + ", " +
                                kContact + R"(, "time": {"dt": 2.5e-4, "end": 0.3, "output_interval": 0.05}})");
  const std::pair<std::string, std::string> cases[] = {
      {"sweep nosuch.json", "nosuch.json"},
      {"sweep box.json --set time/end=1,2", "/json/pointer=value or SCENE:/json/pointer=value"},
      {"sweep box.json --set /time/end=", "with at least one value and no empty one"},
      {"sweep box.json --set /time/end=0.2,,0.3", "with at least one value and no empty one"},
      {"sweep box.json --set /time/end=0.2 --set /time/end=0.3", "twice"},
      {"sweep box.json --set other:/time/end=0.2,0.3", "a scene of the chain (small_box)"},
      {"sweep box.json --jobs 0", "--jobs: expected a number of runs at once >= 1, found 0"},
      {"sweep box.json --seeds 0", "--seeds: expected a number of runs per grid point >= 1, found 0"},
      {"sweep listed.json --seeds 2", "a generator to seed"},
  };
  for (const auto& [command, message] : cases) {
    const auto r = run_cli(dir, command + " -o sw");
    EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << command << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "sw/sweep.csv")) << command;
  }
}

TEST(Sweep, ZipRunsTheKthValuesTogether) {
  ScratchDir dir("sweep-zip");
  spit(dir / "box.json", small_box());
  const auto r = run_cli(dir, "sweep box.json --zip --set /time/end=0.1,0.2 --set /time/output_interval=0.05,0.1 -o sw --no-render");
  ASSERT_EQ(r.status, 0) << r.err;
  const SweepCsv csv = read_sweep_csv(dir / "sw/sweep.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.at(0, "/time/end"), "0.1");
  EXPECT_EQ(csv.at(0, "/time/output_interval"), "0.05");
  EXPECT_EQ(csv.at(1, "/time/end"), "0.2");
  EXPECT_EQ(csv.at(1, "/time/output_interval"), "0.1");
  EXPECT_EQ(std::stod(csv.at(1, "time.to")), 0.2);
  EXPECT_NE(csv.comments[0].find("points of /time/end (2) with /time/output_interval (2)"), std::string::npos) << csv.comments[0];
  const auto bad = run_cli(dir, "sweep box.json --zip --set /time/end=0.1,0.2 --set /time/dt=1e-4 -o sw2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("with --zip, lists of one length"), std::string::npos) << bad.err;
}

TEST(Sweep, ResumeKeepsTheRunsThatFinishedAndRunsTheRest) {
  ScratchDir dir("sweep-resume");
  spit(dir / "box.json", small_box());
  const std::string sweep = "sweep box.json --set /time/end=0.1,0.2,0.3 --jobs 1 -o sw --no-render -q";
  ASSERT_EQ(run_cli(dir, sweep).status, 0);
  const std::string whole = slurp(dir / "sw/sweep.csv");
  // One run lost (as a killed sweep leaves a run not finished): only it runs again.
  fs::remove_all(dir / "sw/run-001");
  const auto kept_time = fs::last_write_time(dir / "sw/run-000/summary.json");
  const auto r = run_cli(dir, sweep + " --resume");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(fs::last_write_time(dir / "sw/run-000/summary.json"), kept_time) << "a finished run was run again";
  EXPECT_TRUE(fs::exists(dir / "sw/run-001/summary.json"));
  const SweepCsv a = read_sweep_csv(dir / "sw/sweep.csv");
  ASSERT_EQ(a.rows.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(a.at(k, "exit_status"), "0");
  spit(dir / "whole.csv", whole);
  EXPECT_EQ(a.at(1, "final.kinetic_energy"), read_sweep_csv(dir / "whole.csv").at(1, "final.kinetic_energy"));
  // Another grid in the folder: nothing is kept.
  const auto other = run_cli(dir, "sweep box.json --set /time/end=0.1,0.25 --jobs 1 -o sw --no-render -q --resume");
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_NE(fs::last_write_time(dir / "sw/run-000/summary.json"), kept_time);
}

}  // namespace
}  // namespace debrisbox
