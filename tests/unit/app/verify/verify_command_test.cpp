// `debrisbox verify` (src/app/verify/verify_command.h): the scene files of each mode, found in the source tree when
// the working directory has no scenes/, and the refusals before any run (exit 2). (A whole quick study: tests/verify/
// verify_cli_test.cpp, with the program.)
#include "app/verify/verify_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/exit_status.h"
#include "app/run/output_folder.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::stderr_of;
using test_support::TempDir;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(VerifyCommand, EachModeHasItsSceneFiles) {
  const std::vector<std::string> quick = verify_scene_files(true);
  ASSERT_EQ(quick.size(), 1u);
  EXPECT_TRUE(ends_with(quick[0], "scenes/verify/small_flow.json")) << quick[0];
  const std::vector<std::string> full = verify_scene_files(false);
  ASSERT_EQ(full.size(), 4u);
  for (const char* name : {"dry_avalanche.json", "debris_flow.json", "wall_impact.json", "deposition.json"}) {
    EXPECT_TRUE(std::any_of(full.begin(), full.end(), [&](const std::string& f) { return ends_with(f, name); })) << name;
  }
  for (const std::string& f : full) EXPECT_TRUE(fs::exists(f)) << f;
}

TEST(VerifyCommand, BadOptionsAndAFolderInUseAreRefusedBeforeAnyRun) {
  TempDir dir("verify_command");
  VerifyOptions o;
  o.quick = true;
  o.output_dir = (dir / "verify").string();
  o.quiet = true;
  o.seeds = 1;
  int status = -1;
  EXPECT_EQ(stderr_of(status, [&] { return verify_command(o); }),
            "error: <scene>: --seeds: expected at least 2 seeds (a spread needs two runs), found 1\n");
  EXPECT_EQ(status, kExitBadInput);
  o.seeds = 2;
  o.jobs = 0;
  EXPECT_EQ(stderr_of(status, [&] { return verify_command(o); }),
            "error: <scene>: --jobs: expected a number of runs at once >= 1, found 0\n");
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_FALSE(fs::exists(dir / "verify"));
  o.jobs = 1;
  const OutputFolder held(o.output_dir, false, true);
  EXPECT_CONTAINS(stderr_of(status, [&] { return verify_command(o); }),
                  "error: " + o.output_dir + ": -o: expected an output folder no other run is writing into");
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_FALSE(fs::exists(dir / "verify" / "analytic.csv")) << "not even the analytic part";
}

}  // namespace
}  // namespace debrisbox
