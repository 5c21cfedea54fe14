// `debrisbox export csv` (src/app/export/export_command.h): a run folder's final state or a checkpoint file's as
// a state CSV that reads back to the same disks, where it goes by default, what it prints, and exit 2 for a source
// that is neither a finished run nor a checkpoint.
#include "app/export/export_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/exit_status.h"
#include "io/states/checkpoint.h"
#include "io/states/state_csv.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "sim/checkpoint_state.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::read_text;
using test_support::stderr_of;
using test_support::stdout_of;
using test_support::TempDir;

// A checkpoint at t = 0.01 s of three disks, one of them removed, written to `file`.
Checkpoint write_state(const fs::path& file) {
  const Scene s = load_scene_text(R"({"particles": {"list": [{"position": [0, 1], "radius": 0.1, "velocity": [1, 0]},
      {"position": [1, 1], "radius": 0.2, "fixed": true}, {"position": [9, 1], "radius": 0.1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-3, "end": 1}})",
                                  "state.json");
  const auto sim = make_simulation(s, initial_state(s));
  for (int k = 0; k < 10; ++k) sim->step();
  sim->remove_outside({-5, -5}, {5, 5});
  const Checkpoint c = make_checkpoint(*sim, "state", "0123456789abcdef");
  fs::create_directories(file.parent_path());
  write_checkpoint(file, c);
  return c;
}

TEST(ExportCommand, TheCheckpointOfASourceIsTheFileOrTheRunsFinalState) {
  TempDir dir("export_command");
  fs::create_directories(dir / "run");
  EXPECT_EQ(export_checkpoint_path(dir / "run"), dir / "run" / "checkpoints" / "final.ckpt");
  EXPECT_EQ(export_checkpoint_path(dir / "t1.ckpt"), dir / "t1.ckpt");
}

TEST(ExportCommand, ARunsFinalStateBecomesStateCsvThatReadsBackToTheSameDisks) {
  TempDir dir("export_command");
  const Checkpoint c = write_state(dir / "run" / "checkpoints" / "final.ckpt");
  ExportOptions o;
  o.source = (dir / "run").string();
  int status = -1;
  const std::string out = stdout_of(status, [&] { return export_command(o); });
  EXPECT_EQ(status, kExitDone);
  const fs::path csv = dir / "run" / "state.csv";
  EXPECT_EQ(out, "exported 2 disks (time 0.01 s) to " + csv.string() + "\n") << "the removed disk left out";
  const std::string text = read_text(csv);
  EXPECT_EQ(text.rfind("# debrisbox ", 0), 0u);
  EXPECT_CONTAINS(text.substr(0, text.find('\n')), ", scene state (hash 0123456789abcdef), time 0.01");
  const std::vector<StateDisk> disks = parse_state_csv(text, csv.string());
  ASSERT_EQ(disks.size(), 2u);
  EXPECT_EQ(disks[0].x, c.x[0]);
  EXPECT_EQ(disks[0].vx, c.vx[0]) << "bit for bit";
  EXPECT_TRUE(disks[1].fixed);
}

TEST(ExportCommand, ACheckpointFileGoesNextToItselfOrWhereAsked) {
  TempDir dir("export_command");
  write_state(dir / "t0.01.ckpt");
  ExportOptions o;
  o.source = (dir / "t0.01.ckpt").string();
  int status = -1;
  stdout_of(status, [&] { return export_command(o); });
  EXPECT_EQ(status, kExitDone);
  EXPECT_TRUE(fs::exists(dir / "t0.01.csv"));
  o.output = (dir / "heap.csv").string();
  stdout_of(status, [&] { return export_command(o); });
  EXPECT_TRUE(fs::exists(dir / "heap.csv"));
}

TEST(ExportCommand, ASourceThatIsNeitherIsRefusedWithExitTwo) {
  TempDir dir("export_command");
  fs::create_directories(dir / "unfinished");
  ExportOptions o;
  o.source = (dir / "unfinished").string();
  int status = -1;
  std::string err = stderr_of(status, [&] { return export_command(o); });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_EQ(err, "error: " + o.source + " has no checkpoints/final.ckpt (the final state of a finished run; export a "
                 "checkpoint file of the run instead)\n");
  o.source = (dir / "none.ckpt").string();
  err = stderr_of(status, [&] { return export_command(o); });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_EQ(err, "error: " + o.source + " is neither a run folder nor a checkpoint file\n");
}

}  // namespace
}  // namespace debrisbox
