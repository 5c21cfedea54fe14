// How a child ended (src/process/child_exit.h): the exit code or the signal, the shell's single number, and the
// words messages use. From real processes' wait statuses in child_process_test.cpp.
#include "process/child_exit.h"

#include <gtest/gtest.h>

#include <csignal>

namespace debrisbox {
namespace {

TEST(ChildExit, AnExitCodeIsItsOwnShellNumber) {
  const ChildExit s = ChildExit::exited(3);
  EXPECT_FALSE(s.success());
  EXPECT_FALSE(s.killed());
  EXPECT_EQ(s.exit_code(), 3);
  EXPECT_EQ(s.signal(), 0);
  EXPECT_EQ(s.shell_code(), 3);
  EXPECT_EQ(s.describe(), "exit status 3");
  EXPECT_TRUE(ChildExit::exited(0).success());
  EXPECT_EQ(ChildExit::exited(0).describe(), "exit status 0");
}

TEST(ChildExit, ASignalIs128PlusItForTheShell) {
  const ChildExit s = ChildExit::killed_by(SIGKILL);
  EXPECT_FALSE(s.success());
  EXPECT_TRUE(s.killed());
  EXPECT_EQ(s.signal(), SIGKILL);
  EXPECT_EQ(s.exit_code(), 0);
  EXPECT_EQ(s.shell_code(), 128 + 9);
  EXPECT_EQ(s.describe(), "signal 9");
  // A process that exits 137 is not one killed by SIGKILL, though the shell prints the same number.
  EXPECT_NE(ChildExit::exited(137), s);
}

}  // namespace
}  // namespace debrisbox
