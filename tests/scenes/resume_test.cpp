// Kill and resume, as a user meets them: a run killed (SIGKILL) at any moment and continued with
// `--resume auto` writes every file byte for byte as the uninterrupted run does; SIGTERM leaves a checkpoint
// and a stated exit status; what a killed run leaves behind is cleared; a folder in use is refused; a full
// disk fails with the file named and the earlier outputs intact.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <fcntl.h>

#include <chrono>
#include <cstring>
#include <csignal>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "cli_fixture.h"
#include "io/binary_stream.h"
#include "io/states/checkpoint.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;

// 400 disks released on a 30-degree chute (the slope's frame: gravity tilted) against a dam that records
// forces, with the flow analyses, a scheduled checkpoint, frames and a video, ParaView files with the contact
// network: every kind of output. A rolling checkpoint every 0.3 s of wall time, so that a kill finds one (each
// makes every file durable: fsyncs, which on some disks cost tens of milliseconds).
std::string chute(const std::string& end = "3.0", const std::string& checkpoint = "1.2") {
  return R"({
    "name": "chute",
    "gravity": [4.905, -8.496],
    "particles": {"generator": {"region": {"min": [0.3, 0.3], "max": [18, 7]}, "count": 400,
                  "median_radius": 0.2, "sigma": 0.2, "min_radius": 0.12, "max_radius": 0.35, "seed": 5}},
    "geometry": {"walls": [{"name": "back", "points": [[0, 9], [0, 0]]},
                           {"name": "bed", "points": [[0, 0], [36, 0]], "element_length": 0.5},
                           {"name": "dam", "points": [[36, 0], [36, 9]], "record_forces": true, "element_length": 0.5}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.05}},
    "analysis": {"bed": "bed", "profiles": {"times": [1.0, 2.0]}, "fields": {"times": [1.5]}},
    "time": {"dt": 2.5e-4, "end": )" + end + R"(, "output_interval": 0.05},
    "output": {"checkpoints": [)" + checkpoint + R"(], "checkpoint_every": 0.3,
               "frames": {"fps": 20, "width": 160, "height": 96}, "vtk": {"interval": 0.1, "contacts": true}}})";
}

std::set<std::string> files_of(const fs::path& dir) {
  std::set<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).string());
  }
  out.erase(".debrisbox.lock");
  return out;
}

nlohmann::json results_of(const fs::path& summary_file) {
  nlohmann::json s = nlohmann::json::parse(slurp(summary_file));
  s.erase("process");  // describes the process: wall time, rate, where it resumed
  if (s.contains("frames")) s["frames"].erase("video");  // names the folder
  return s;
}

// Every file of `b` is the file of `a`, byte for byte (summary.json: its results).
void expect_same_outputs(const fs::path& a, const fs::path& b, const std::string& what) {
  const std::set<std::string> fa = files_of(a), fb = files_of(b);
  for (const std::string& f : fa) EXPECT_TRUE(fb.count(f)) << what << ": " << f << " missing";
  for (const std::string& f : fb) EXPECT_TRUE(fa.count(f)) << what << ": " << f << " not in the uninterrupted run";
  for (const std::string& f : fa) {
    if (!fb.count(f)) continue;
    if (f == "summary.json") {
      EXPECT_EQ(results_of(a / f), results_of(b / f)) << what;
    } else {
      EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << what << ": " << f << " differs";
    }
  }
}

TEST(Resume, KilledAtSeededMomentsAndResumedWritesEveryFileAsTheUninterruptedRun) {
  ScratchDir dir("kill");
  spit(dir / "chute.json", chute());
  const auto t0 = std::chrono::steady_clock::now();
  const auto ref = run_cli(dir, "chute.json -o ref");
  ASSERT_EQ(ref.status, 0) << ref.err;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(fs::exists(dir / "ref/chute.mp4"));
  ASSERT_TRUE(fs::exists(dir / "ref/wall_dam.csv"));
  ASSERT_TRUE(fs::exists(dir / "ref/fields/t1.5.csv"));

  std::mt19937 random(20261216);
  std::uniform_real_distribution<double> moment(0.15, 0.85);
  int resumed_from_a_checkpoint = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const std::string out = "kill" + std::to_string(trial);
    const double at = moment(random) * seconds;
    const pid_t pid = testing::spawn_cli(dir, "chute.json -o " + out);
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGKILL);
    testing::wait_cli(pid);
    const auto resumed = run_cli(dir, "chute.json -o " + out + " --resume auto");
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    if (resumed.err.find("resuming from") != std::string::npos) ++resumed_from_a_checkpoint;
    expect_same_outputs(dir / "ref", dir / out, "killed at " + std::to_string(at) + " s of " + std::to_string(seconds));
    EXPECT_FALSE(fs::exists(dir / out / "checkpoints/auto.ckpt")) << "superseded by final.ckpt";
  }
  EXPECT_GE(resumed_from_a_checkpoint, 1) << "no kill landed after a checkpoint: the test did not exercise a resume";
}

// Resuming from each kind of checkpoint of a finished run (scheduled, final) into its own folder and into
// another one: the same files again (the frames before the checkpoint come from the run's folder).
TEST(Resume, FromAnyCheckpointOfAFinishedRunIntoAnyFolder) {
  ScratchDir dir("any");
  spit(dir / "chute.json", chute("2.0"));
  ASSERT_EQ(run_cli(dir, "chute.json -o ref").status, 0);
  ASSERT_EQ(run_cli(dir, "chute.json -o first").status, 0);
  const auto from_t = run_cli(dir, "chute.json -o first --resume first/checkpoints/t1.2.ckpt");
  ASSERT_EQ(from_t.status, 0) << from_t.err;
  expect_same_outputs(dir / "ref", dir / "first", "resumed at 1.2 s in its own folder");
  const auto elsewhere = run_cli(dir, "chute.json -o second --resume first/checkpoints/t1.2.ckpt");
  ASSERT_EQ(elsewhere.status, 0) << elsewhere.err;
  expect_same_outputs(dir / "ref", dir / "second", "resumed at 1.2 s into another folder");
  // From the final state: nothing left to simulate, every output written again.
  const auto again = run_cli(dir, "chute.json -o third --resume first");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("final.ckpt"), std::string::npos) << again.err;
  expect_same_outputs(dir / "ref", dir / "third", "resumed from final.ckpt");
}

TEST(Resume, SigtermWritesACheckpointAndExits143) {
  ScratchDir dir("term");
  spit(dir / "chute.json", chute());
  ASSERT_EQ(run_cli(dir, "chute.json -o ref").status, 0);
  const pid_t pid = testing::spawn_cli(dir, "chute.json -o run --set /output/checkpoint_every=0");
  // The signal handler is installed after the scene is planned and before the output folder is made: wait for
  // the folder (a loaded machine plans slowly; a fixed sleep sent the signal before the handler was there).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "run") && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  const int status = testing::wait_cli(pid);
  if (status == 0) GTEST_SKIP() << "the run finished before the signal";
  EXPECT_EQ(status, 143);
  const std::string err = slurp(dir / ".stderr");
  EXPECT_NE(err.find("interrupted by SIGTERM"), std::string::npos) << err;
  EXPECT_NE(err.find("--resume auto"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "run/checkpoints/auto.ckpt"));
  EXPECT_FALSE(fs::exists(dir / "run/summary.json")) << "summary.json only when the run finished";
  EXPECT_TRUE(fs::exists(dir / "run/series.csv")) << "the series so far is flushed with the checkpoint";
  const auto resumed = run_cli(dir, "chute.json -o run --set /output/checkpoint_every=0 --resume auto");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  // checkpoint_every is not part of the scene's identity, but summary.json echoes the settings used.
  nlohmann::json a = results_of(dir / "ref/summary.json"), b = results_of(dir / "run/summary.json");
  a["settings"]["output"].erase("checkpoint_every");
  b["settings"]["output"].erase("checkpoint_every");
  a["scene"].erase("overrides");  // the --set given, which the report repeats: here only the run's has one
  b["scene"].erase("overrides");
  EXPECT_EQ(a, b);
  EXPECT_EQ(slurp(dir / "ref/snapshots.bin"), slurp(dir / "run/snapshots.bin"));
  EXPECT_EQ(slurp(dir / "ref/checkpoints/final.ckpt"), slurp(dir / "run/checkpoints/final.ckpt"));
}

TEST(Resume, AFreshRunClearsWhatAKilledRunLeft) {
  ScratchDir dir("leftovers");
  spit(dir / "chute.json", chute("0.3", "0.1"));
  // What a run killed in the middle of writing leaves: temporary files of a process that is gone, a
  // partial snapshots.bin, a rolling checkpoint, an old summary.
  const std::string dead = "999999999";
  for (const std::string& f : std::vector<std::string>{".series.csv.tmp." + dead, ".chute.mp4.tmp." + dead,
                                                       "checkpoints/.t1.ckpt.tmp." + dead, ".snapshots.bin.partial",
                                                       "vtk/.disks_00003.vtp.tmp." + dead,
                                                       "checkpoints/auto.ckpt", "summary.json"}) {
    spit(dir / "out" / f, "left by a killed run");
  }
  const auto r = run_cli(dir, "chute.json -o out --set /output/frames/video=false");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("removed what an interrupted run left"), std::string::npos) << r.err;
  for (const auto& e : fs::recursive_directory_iterator(dir / "out")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << e.path();
    EXPECT_EQ(name.find(".partial"), std::string::npos) << e.path();
  }
  EXPECT_NE(slurp(dir / "out/summary.json"), "left by a killed run");
  EXPECT_FALSE(fs::exists(dir / "out/checkpoints/auto.ckpt"));
}

TEST(Resume, AFolderInUseIsRefused) {
  ScratchDir dir("locked");
  spit(dir / "chute.json", chute("0.2", "0.1"));
  fs::create_directories(dir / "out");
  const int fd = ::open((dir / "out/.debrisbox.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const auto r = run_cli(dir, "chute.json -o out");
  ::close(fd);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("in use by debrisbox process"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out/series.csv"));
}

TEST(Resume, AnOldOrForeignCheckpointIsRefusedSayingWhy) {
  ScratchDir dir("old");
  spit(dir / "chute.json", chute("0.2", "0.1"));
  BinaryWriter old;
  old.str("debrisbox-checkpoint");
  old.u32(1);
  spit(dir / "old.ckpt", old.bytes());
  const auto r = run_cli(dir, "chute.json --resume old.ckpt");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("checkpoint format 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("older debrisbox"), std::string::npos) << r.err;
  spit(dir / "foreign.ckpt", "P6\n160 96\n255\n");
  const auto f = run_cli(dir, "chute.json --resume foreign.ckpt");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("not a debrisbox checkpoint"), std::string::npos) << f.err;
  // A checkpoint written without frames cannot continue them.
  ASSERT_EQ(run_cli(dir, "chute.json -o bare --no-render").status, 0);
  const auto frames = run_cli(dir, "chute.json -o framed --resume bare/checkpoints/final.ckpt");
  EXPECT_EQ(frames.status, 2);
  EXPECT_NE(frames.err.find("--no-render"), std::string::npos) << frames.err;
}

// A small tmpfs mounted for the life of the object (root only).
class SmallFileSystem {
 public:
  SmallFileSystem(const fs::path& at, const char* size) : at_(at) {
    fs::create_directories(at_);
    mounted_ = ::mount("tmpfs", at_.c_str(), "tmpfs", 0, size) == 0;
    error_ = mounted_ ? 0 : errno;
  }
  ~SmallFileSystem() {
    if (mounted_) ::umount(at_.c_str());
  }
  bool mounted() const { return mounted_; }
  int error() const { return error_; }

 private:
  fs::path at_;
  bool mounted_ = false;
  int error_ = 0;
};

// The output file system fills up: exit 1 naming the file, every checkpoint left there still loads and
// every CSV left there is whole (writes are atomic). Needs root for a small tmpfs.
TEST(Resume, AFullDiskFailsNamingTheFileAndKeepsEarlierOutputsIntact) {
  ScratchDir dir("full");
  const fs::path mnt = dir / "small";
  const SmallFileSystem small(mnt, "size=1536k");
  if (!small.mounted()) GTEST_SKIP() << "cannot mount a small tmpfs (needs root): " << std::strerror(small.error());
  spit(dir / "chute.json", chute("3.0"));
  // The ParaView files only at the start and the end: the frames and checkpoints fill the disk, as before them.
  const auto r = run_cli(dir, "chute.json -o small/out --set /output/frames/width=480 --set /output/frames/height=288"
                              " --set /output/vtk/interval=3 --set /output/vtk/contacts=false");
  const std::set<std::string> left = files_of(mnt / "out");
  std::vector<std::string> checkpoints, csvs;
  for (const std::string& f : left) {
    if (f.ends_with(".ckpt")) checkpoints.push_back(f);
    if (f.ends_with(".csv")) csvs.push_back(f);
  }
  for (const std::string& f : checkpoints) {
    EXPECT_NO_THROW(read_checkpoint(mnt / "out" / f)) << f;
  }
  for (const std::string& f : csvs) {
    const std::string text = slurp(mnt / "out" / f);
    EXPECT_TRUE(!text.empty() && text.back() == '\n') << f << " is cut";
  }
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("small/out/"), std::string::npos) << "names the file: " << r.err;
  EXPECT_FALSE(checkpoints.empty()) << "the scheduled and rolling checkpoints before the disk filled";
}

}  // namespace
}  // namespace debrisbox
