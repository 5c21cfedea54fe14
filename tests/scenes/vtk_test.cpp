// output.vtk as a ParaView user meets it: a small run's vtk/ folder read back through Debian's VTK
// (/usr/bin/python3 with python3-vtk9, tests/tools/vtk_readback.py; the test fails without it, it never
// skips), with the counts and values of the run's own outputs (final.ckpt, series.csv); a resumed run ending
// with the same files; bad blocks refused with exit 2 naming the JSON path; `check` saying what it writes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_fixture.h"
#include "io/states/checkpoint.h"
#include "model/wall_segments.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;

// 120 disks fall into a box whose floor records forces: contacts with each other and with three walls.
std::string box(const std::string& vtk = R"({"contacts": true})") {
  return R"({
    "name": "vtkbox",
    "particles": {"generator": {"region": {"min": [0.3, 0.3], "max": [5.7, 4]}, "count": 120,
                  "median_radius": 0.15, "sigma": 0.2, "min_radius": 0.1, "max_radius": 0.25, "seed": 3}},
    "geometry": {"walls": [{"name": "left", "points": [[0, 6], [0, 0]]},
                           {"name": "floor", "points": [[0, 0], [6, 0]], "element_length": 0.5, "record_forces": true},
                           {"name": "right", "points": [[6, 0], [6, 6]]}]},
    "contact": {"particle_particle": {"kn": 4e6, "ks": 1e6, "mu": 0.4, "restitution": 0.3},
                "particle_wall": {"kn": 4e6, "ks": 1e6, "mu": 0.4, "restitution": 0.3}},
    "time": {"dt": 2.5e-4, "end": 0.4, "output_interval": 0.05},
    "output": {"checkpoints": [0.2], "checkpoint_every": 0, "vtk": )" + vtk + "}}";
}

nlohmann::json read_back(const fs::path& pvd) {
  const std::string cmd = "/usr/bin/python3 '" + testing::source_path("tests/tools/vtk_readback.py") + "' '" +
                          pvd.string() + "' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string text;
  char buf[65536];
  for (std::size_t n; pipe && (n = fread(buf, 1, sizeof buf, pipe)) > 0;) text.append(buf, n);
  const int status = pipe ? pclose(pipe) : -1;
  EXPECT_EQ(status, 0) << "VTK's Python (python3-vtk9 for /usr/bin/python3) could not read " << pvd << ":\n" << text;
  return status == 0 ? nlohmann::json::parse(text) : nlohmann::json::object();
}

// The rows of series.csv: time, and touching contacts (column 6).
std::vector<std::pair<double, long>> series_rows(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::vector<std::pair<double, long>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    rows.emplace_back(std::stod(cells[0]), std::stol(cells[5]));
  }
  return rows;
}

void expect_close(double expected, double actual, const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), 1e-12 * std::max(1.0, std::abs(expected))) << what;
}

long sum_of(const nlohmann::json& values) {
  long s = 0;
  for (const auto& v : values) s += v.get<long>();
  return s;
}

TEST(Vtk, ARunReadsBackInVtkWithTheRunsOwnCountsAndValues) {
  ScratchDir dir("vtk-read");
  spit(dir / "box.json", box());
  const auto r = run_cli(dir, "box.json -o run -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json vtk = read_back(dir / "run/vtk/run.pvd");
  ASSERT_TRUE(vtk.contains("entries"));
  EXPECT_NE(vtk["comment"].get<std::string>().find("debrisbox"), std::string::npos);
  EXPECT_NE(vtk["comment"].get<std::string>().find("scene vtkbox"), std::string::npos);

  // One time per series row (0, 0.05, ..., 0.4), each with disks, walls and contacts.
  const auto rows = series_rows(dir / "run/series.csv");
  ASSERT_EQ(vtk["entries"].size(), 3 * rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (int part = 0; part < 3; ++part) {
      const nlohmann::json& e = vtk["entries"][3 * k + static_cast<std::size_t>(part)];
      EXPECT_NEAR(e["time"].get<double>(), rows[k].first, 1e-9) << k;
      EXPECT_EQ(e["part"].get<int>(), part);
    }
  }
  const nlohmann::json& entries = vtk["entries"];
  const nlohmann::json& disks = vtk["files"][entries[entries.size() - 3]["file"].get<std::string>()];
  const nlohmann::json& walls = vtk["files"][entries[entries.size() - 2]["file"].get<std::string>()];
  const nlohmann::json& contacts = vtk["files"][entries[entries.size() - 1]["file"].get<std::string>()];
  EXPECT_NE(disks["comment"].get<std::string>().find("scene vtkbox"), std::string::npos);
  EXPECT_EQ(disks["field_data"]["TimeValue"][0].get<double>(), entries.back()["time"].get<double>());

  // The disks are the final state, value for value.
  const Checkpoint final_state = read_checkpoint(dir / "run/checkpoints/final.ckpt");
  std::size_t alive = 0;
  for (std::size_t i = 0; i < final_state.x.size(); ++i) {
    if (!final_state.alive[i]) continue;
    const std::string who = "disk " + std::to_string(i);
    EXPECT_EQ(disks["point_data"]["id"][alive].get<long>(), static_cast<long>(i));
    expect_close(final_state.x[i], disks["points"][alive][0].get<double>(), who + " x");
    expect_close(final_state.y[i], disks["points"][alive][1].get<double>(), who + " y");
    EXPECT_EQ(disks["points"][alive][2].get<double>(), 0.0);
    expect_close(final_state.vx[i], disks["point_data"]["velocity"][alive][0].get<double>(), who + " vx");
    expect_close(final_state.vy[i], disks["point_data"]["velocity"][alive][1].get<double>(), who + " vy");
    expect_close(final_state.omega[i], disks["point_data"]["angular_velocity"][alive].get<double>(), who + " omega");
    expect_close(final_state.radius[i], disks["point_data"]["radius"][alive].get<double>(), who + " radius");
    EXPECT_EQ(disks["point_data"]["fixed"][alive].get<int>(), final_state.fixed[i]);
    EXPECT_EQ(disks["point_data"]["radius_class"][alive].get<int>(), 0) << "r < 0.5 m: the first class";
    ++alive;
  }
  EXPECT_EQ(alive, 120u);
  EXPECT_EQ(disks["points"].size(), alive);

  // Every wall element is a line; the floor (wall 1) carries the heap.
  const Scene scene = load_scene((dir / "box.json").string());
  ASSERT_EQ(walls["lines"].size(), build_wall_segments(scene.walls).size());
  double floor_load = 0.0;
  for (std::size_t k = 0; k < walls["lines"].size(); ++k) {
    if (walls["cell_data"]["wall"][k].get<int>() == 1) floor_load += walls["cell_data"]["normal_force"][k].get<double>();
    else EXPECT_EQ(walls["cell_data"]["normal_force"][k].get<double>(), 0.0) << "a wall that records nothing";
  }
  EXPECT_GT(floor_load, 0.0);

  // Touching contacts: each pair line is counted by both its disks, each wall contact by one, and the series
  // counts pairs and wall contacts once.
  const long pair_lines = static_cast<long>(contacts["lines"].size());
  EXPECT_GT(pair_lines, 20);
  EXPECT_EQ(sum_of(disks["point_data"]["contacts"]) - pair_lines, rows.back().second);
  for (const auto& f : contacts["cell_data"]["normal_force"]) EXPECT_GE(f.get<double>(), 0.0);
}

// A run resumed from its scheduled checkpoint, into its own folder and into another, ends with the same
// vtk/ files (the earlier ones copied), and a resume from final.ckpt writes them again.
TEST(Vtk, AResumedRunEndsWithTheSameFilesAndListing) {
  ScratchDir dir("vtk-resume");
  spit(dir / "box.json", box());
  ASSERT_EQ(run_cli(dir, "box.json -o own -q").status, 0);
  fs::create_directories(dir / "ref");
  fs::copy(dir / "own/vtk", dir / "ref/vtk");
  ASSERT_EQ(run_cli(dir, "box.json -o own -q --resume own/checkpoints/t0.2.ckpt").status, 0);
  ASSERT_EQ(run_cli(dir, "box.json -o other -q --resume own/checkpoints/t0.2.ckpt").status, 0);
  ASSERT_EQ(run_cli(dir, "box.json -o final -q --resume own").status, 0);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "ref/vtk")) {
    const std::string name = e.path().filename().string();
    if (name[0] == '.') continue;
    ++files;
    for (const char* run : {"own", "other", "final"}) {
      EXPECT_TRUE(slurp(e.path()) == slurp(dir / run / "vtk" / name)) << run << ": " << name << " differs or is missing";
    }
  }
  EXPECT_EQ(files, 3u * 9u + 1u);  // 9 times of disks, walls, contacts; run.pvd
  for (const char* run : {"own", "other", "final"}) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir / run / "vtk")) n += e.path().filename().string()[0] != '.';
    EXPECT_EQ(n, files) << run;
  }
}

TEST(Vtk, BadBlocksAreRefusedNamingTheirPath) {
  ScratchDir dir("vtk-bad");
  const std::pair<std::string, std::string> cases[] = {
      {R"({"interval": 0})", "/output/vtk/interval"},     {R"({"interval": -0.1})", "/output/vtk/interval"},
      {R"({"interval": "often"})", "/output/vtk/interval"}, {R"({"interval": 1e-5})", "/output/vtk/interval"},
      {R"({"contacts": "yes"})", "/output/vtk/contacts"},   {R"({"points": true})", "/output/vtk"},
      {R"(true)", "/output/vtk"}};
  for (const auto& [block, path] : cases) {
    spit(dir / "box.json", box(block));
    const auto r = run_cli(dir, "box.json -o run -q");
    EXPECT_EQ(r.status, 2) << block;
    EXPECT_NE(r.err.find("box.json: " + path), std::string::npos) << block << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "run")) << block;
  }
}

TEST(Vtk, CheckAndSetSayAndChangeWhatIsWritten) {
  ScratchDir dir("vtk-check");
  spit(dir / "box.json", box("{}"));
  const auto c = run_cli(dir, "check box.json");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("vtk/run.pvd every 0.05 s (9 times: disks, walls)"), std::string::npos) << c.out;
  const auto set = run_cli(dir, "check box.json --set /output/vtk/interval=0.2 --set /output/vtk/contacts=true");
  EXPECT_NE(set.out.find("vtk/run.pvd every 0.2 s (3 times: disks, walls, contacts)"), std::string::npos) << set.out;
  ASSERT_EQ(run_cli(dir, "box.json -o run -q --set /output/vtk/interval=0.2").status, 0);
  const nlohmann::json vtk = read_back(dir / "run/vtk/run.pvd");
  ASSERT_EQ(vtk["entries"].size(), 6u);  // 0, 0.2, 0.4: disks and walls
  EXPECT_FALSE(fs::exists(dir / "run/vtk/contacts_00000.vtp"));
  // Without the block: no folder.
  spit(dir / "plain.json", box("{}").replace(box("{}").find(R"(, "vtk": {})"), 11, ""));
  ASSERT_EQ(run_cli(dir, "plain.json -o plain -q").status, 0);
  EXPECT_FALSE(fs::exists(dir / "plain/vtk"));
}

}  // namespace
}  // namespace debrisbox
