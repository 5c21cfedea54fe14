// Crash-safe file writing (src/io/atomic_file.h): whole files and streamed files appear only complete,
// nothing temporary is left behind, and failures name the path.
#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class AtomicFileTest : public ::testing::Test {
 protected:
  test_support::TempDir temp_{"debrisbox_io_test"};
  const fs::path dir_ = temp_.path();

  std::vector<std::string> entries(const fs::path& directory) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(AtomicFileTest, WritesAndReadsBack) {
  const std::string contents("binary\0data\n", 12);
  write_file_atomically(dir_ / "out.bin", contents);
  EXPECT_EQ(read_file(dir_ / "out.bin"), contents);
}

TEST_F(AtomicFileTest, WritesEmptyFile) {
  write_file_atomically(dir_ / "empty", "");
  EXPECT_EQ(read_file(dir_ / "empty"), "");
}

TEST_F(AtomicFileTest, OverwritesExistingFile) {
  write_file_atomically(dir_ / "out.txt", "a much longer first version\n");
  write_file_atomically(dir_ / "out.txt", "second\n");
  EXPECT_EQ(read_file(dir_ / "out.txt"), "second\n");
}

TEST_F(AtomicFileTest, CreatesParentDirectories) {
  write_file_atomically(dir_ / "a" / "b" / "c" / "out.txt", "deep");
  EXPECT_EQ(read_file(dir_ / "a" / "b" / "c" / "out.txt"), "deep");
}

TEST_F(AtomicFileTest, LeavesNoTempFileBehind) {
  write_file_atomically(dir_ / "out.txt", "one");
  write_file_atomically(dir_ / "out.txt", "two");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicFileTest, FailsWhenParentIsARegularFile) {
  write_file_atomically(dir_ / "plain", "old contents");
  const fs::path target = dir_ / "plain" / "out.txt";
  try {
    write_file_atomically(target, "new");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "plain").string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOTDIR)), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(dir_ / "plain"), "old contents");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"plain"});
}

TEST_F(AtomicFileTest, FailedRenameKeepsTargetAndRemovesTempFile) {
  // A non-empty directory cannot be replaced by a file, so the rename step fails.
  write_file_atomically(dir_ / "target" / "inside.txt", "kept");
  EXPECT_THROW(write_file_atomically(dir_ / "target", "new"), std::runtime_error);
  EXPECT_EQ(read_file(dir_ / "target" / "inside.txt"), "kept");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"target"});
}

TEST_F(AtomicFileTest, StreamedFileAppearsOnlyOnCommit) {
  write_file_atomically(dir_ / "log.bin", "old");
  {
    AtomicFileWriter w(dir_ / "log.bin");
    w.write("one ");
    w.write("two");
    EXPECT_EQ(read_file(dir_ / "log.bin"), "old");  // the old file until commit
    w.commit();
    EXPECT_THROW(w.write("late"), std::runtime_error);
  }
  EXPECT_EQ(read_file(dir_ / "log.bin"), "one two");
  {
    AtomicFileWriter w(dir_ / "log.bin");
    w.write("abandoned");
  }  // no commit: nothing changes, no temporary is left
  EXPECT_EQ(read_file(dir_ / "log.bin"), "one two");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"log.bin"});
}

TEST_F(AtomicFileTest, ReadingMissingFileNamesThePath) {
  const fs::path missing = dir_ / "missing.txt";
  try {
    read_file(missing);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace debrisbox
