// Finding a program as a shell does (src/process/program_path.h), in a temporary tree of fake executables.
#include "process/program_path.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

class ProgramPathTest : public ::testing::Test {
 protected:
  test_support::TempDir dir_{"debrisbox_program_path"};

  // An empty script at dir/name with `mode`.
  fs::path script(const std::string& dir, const std::string& name, mode_t mode) {
    fs::create_directories(dir_ / dir);
    const fs::path p = dir_ / dir / name;
    std::ofstream(p) << "#!/bin/sh\n";
    ::chmod(p.c_str(), mode);
    return p;
  }
  std::string path_of(std::initializer_list<const char*> dirs) {
    std::string list;
    for (const char* d : dirs) list += (list.empty() ? "" : ":") + (dir_ / d).string();
    return list;
  }
};

TEST_F(ProgramPathTest, TheFirstExecutableFileOnThePathWins) {
  script("plain", "tool", 0644);  // not executable: skipped
  fs::create_directories(dir_ / "folder" / "tool");  // a directory, though searchable: skipped
  const fs::path second = script("second", "tool", 0755);
  script("third", "tool", 0755);
  EXPECT_EQ(find_on_path("tool", path_of({"plain", "folder", "second", "third"})), second);
  EXPECT_EQ(find_on_path("tool", path_of({"third", "second"})), dir_ / "third" / "tool");
}

TEST_F(ProgramPathTest, AMissingProgramIsNotFound) {
  script("bin", "tool", 0755);
  EXPECT_FALSE(find_on_path("other", path_of({"bin"})));
  EXPECT_FALSE(find_on_path("", path_of({"bin"})));
  EXPECT_FALSE(find_on_path("tool", path_of({"no_such_dir"})));
}

TEST_F(ProgramPathTest, ARelativeEntryGivesAnAbsolutePath) {
  const fs::path tool = script("bin", "tool", 0755);
  const fs::path relative = fs::relative(dir_ / "bin", fs::current_path());
  const auto found = find_on_path("tool", "/no_such_dir:" + relative.string());
  ASSERT_TRUE(found);
  EXPECT_TRUE(found->is_absolute()) << *found;
  EXPECT_EQ(fs::canonical(*found), fs::canonical(tool));
}

TEST_F(ProgramPathTest, AProgramWithASlashIsNotLookedUp) {
  const fs::path tool = script("bin", "tool", 0755);
  const fs::path plain = script("bin", "plain", 0644);
  EXPECT_EQ(find_on_path(tool.string(), path_of({"elsewhere"})), tool);
  EXPECT_FALSE(find_on_path(plain.string(), path_of({"bin"})));
}

TEST(OwnExecutable, IsThisTestProgram) {
  const fs::path exe = own_executable();
  EXPECT_TRUE(exe.is_absolute());
  EXPECT_EQ(exe.filename(), "unit_tests");
}

}  // namespace
}  // namespace debrisbox
