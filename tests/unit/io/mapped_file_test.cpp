// Read-only mapped files (src/io/mapped_file.h).
#include "io/mapped_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/atomic_file.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class MappedFileTest : public ::testing::Test {
 protected:
  test_support::TempDir temp_{"debrisbox_mapped_test"};
  const fs::path dir_ = temp_.path();
};

TEST_F(MappedFileTest, ShowsTheBytes) {
  const std::string contents("mapped\0bytes", 12);
  write_file_atomically(dir_ / "m.bin", contents);
  write_file_atomically(dir_ / "empty.bin", "");
  EXPECT_EQ(MappedFile(dir_ / "m.bin").bytes(), contents);
  EXPECT_EQ(MappedFile(dir_ / "empty.bin").bytes(), "");
  try {
    MappedFile missing(dir_ / "missing.bin");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.bin"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace debrisbox
