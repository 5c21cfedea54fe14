// Starting and waiting for programs (src/process/child_process.h) with the system's own /bin/true, /bin/false,
// /bin/sh, /bin/cat and /bin/sleep: exit codes and signals, stdin piped or from a file, stdout and stderr to
// files, a working directory, a broken pipe, and programs or files that cannot be opened.
#include "process/child_process.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class ChildProcessTest : public ::testing::Test {
 protected:
  test_support::TempDir dir_{"debrisbox_child_process"};

  SpawnOptions to_file(const fs::path& out) {
    SpawnOptions o;
    o.stdout_to = OutputSink::to_file(out);
    o.stderr_to = OutputSink::same_as_stdout();
    return o;
  }
};

TEST_F(ChildProcessTest, TrueSucceedsAndFalseExitsOne) {
  EXPECT_EQ(spawn("/bin/true", {}).wait(), ChildExit::exited(0));
  const ChildExit f = spawn("/bin/false", {}).wait();
  EXPECT_EQ(f, ChildExit::exited(1));
  EXPECT_EQ(f.describe(), "exit status 1");
  EXPECT_EQ(spawn("/bin/sh", {"-c", "exit 42"}).wait().exit_code(), 42);
}

TEST_F(ChildProcessTest, ASignalDeathIsReportedAsTheSignal) {
  const ChildExit s = spawn("/bin/sh", {"-c", "kill -TERM $$"}).wait();
  EXPECT_TRUE(s.killed());
  EXPECT_EQ(s.signal(), SIGTERM);
  EXPECT_EQ(s.shell_code(), 128 + SIGTERM);
  EXPECT_EQ(s.describe(), "signal 15");
}

TEST_F(ChildProcessTest, TryWaitDoesNotBlockAndSeesTheChildEnd) {
  ChildProcess sleeper = spawn("/bin/sleep", {"30"});
  EXPECT_FALSE(sleeper.try_wait());
  EXPECT_FALSE(sleeper.status());
  sleeper.send_signal(SIGKILL);
  std::optional<ChildExit> s;
  for (int k = 0; k < 500 && !s; ++k) {  // up to 5 s
    s = sleeper.try_wait();
    if (!s) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(s);
  EXPECT_EQ(*s, ChildExit::killed_by(SIGKILL));
  EXPECT_EQ(sleeper.wait(), ChildExit::killed_by(SIGKILL));  // already reaped: the same answer
}

TEST_F(ChildProcessTest, KillAndWaitEndsAChildAtOnce) {
  ChildProcess sleeper = spawn("/bin/sleep", {"30"});
  const auto start = std::chrono::steady_clock::now();
  sleeper.kill_and_wait();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  ASSERT_TRUE(sleeper.status());
  EXPECT_EQ(*sleeper.status(), ChildExit::killed_by(SIGKILL));
}

TEST_F(ChildProcessTest, StdinPipedThroughCatReachesTheFileWhole) {
  // 300 kB: several times a pipe's buffer, so that writing waits on cat reading.
  std::string data;
  for (int k = 0; data.size() < 300000; ++k) data += "line " + std::to_string(k) + "\n";
  const fs::path out = dir_ / "out.txt";
  SpawnOptions o = to_file(out);
  o.stdin_from = InputSource::pipe();
  ChildProcess cat = spawn("/bin/cat", {}, o);
  ASSERT_GE(cat.stdin_fd(), 0);
  EXPECT_EQ(cat.write_stdin(data.data(), data.size()), 0);
  cat.close_stdin();
  EXPECT_EQ(cat.stdin_fd(), -1);
  EXPECT_EQ(cat.wait(), ChildExit::exited(0));
  EXPECT_EQ(contents(out), data);
}

TEST_F(ChildProcessTest, StdinFromAFile) {
  std::ofstream(dir_ / "in.txt") << "from a file\n";
  const fs::path out = dir_ / "out.txt";
  SpawnOptions o = to_file(out);
  o.stdin_from = InputSource::from_file(dir_ / "in.txt");
  EXPECT_TRUE(spawn("/bin/cat", {}, o).wait().success());
  EXPECT_EQ(contents(out), "from a file\n");
}

TEST_F(ChildProcessTest, StdoutAndStderrGoWhereTheyAreSent) {
  const std::string both = "echo out; echo err >&2; echo out2";
  EXPECT_TRUE(spawn("/bin/sh", {"-c", both}, to_file(dir_ / "both.txt")).wait().success());
  EXPECT_EQ(contents(dir_ / "both.txt"), "out\nerr\nout2\n");
  SpawnOptions o;
  o.stdout_to = OutputSink::null();
  o.stderr_to = OutputSink::to_file(dir_ / "err.txt");
  EXPECT_TRUE(spawn("/bin/sh", {"-c", both}, o).wait().success());
  EXPECT_EQ(contents(dir_ / "err.txt"), "err\n");
  std::ofstream(dir_ / "old.txt") << "a longer earlier content\n";
  EXPECT_TRUE(spawn("/bin/sh", {"-c", "echo new"}, to_file(dir_ / "old.txt")).wait().success());
  EXPECT_EQ(contents(dir_ / "old.txt"), "new\n");  // truncated, not overwritten in place
}

TEST_F(ChildProcessTest, ArgumentsAreWordsNotShellText) {
  const std::string word = "it's a $HOME; `x` \"y\"";
  EXPECT_TRUE(spawn("/bin/sh", {"-c", "printf '%s|' \"$@\"", "sh", word, ""}, to_file(dir_ / "w.txt")).wait().success());
  EXPECT_EQ(contents(dir_ / "w.txt"), word + "||");
}

TEST_F(ChildProcessTest, TheWorkingDirectoryIsTheChildsOnly) {
  fs::create_directories(dir_ / "sub");
  SpawnOptions o = to_file(dir_ / "pwd.txt");  // named from this process's directory
  o.working_dir = dir_ / "sub";
  EXPECT_TRUE(spawn("/bin/sh", {"-c", "pwd -P; echo x > here.txt"}, o).wait().success());
  EXPECT_EQ(contents(dir_ / "pwd.txt"), fs::canonical(dir_ / "sub").string() + "\n");
  EXPECT_TRUE(fs::exists(dir_ / "sub" / "here.txt"));
}

TEST_F(ChildProcessTest, AChildThatStoppedReadingGivesEpipeNotSigpipe) {
  SpawnOptions o;
  o.stdin_from = InputSource::pipe();
  ChildProcess t = spawn("/bin/true", {}, o);
  EXPECT_EQ(t.wait(), ChildExit::exited(0));
  const std::string data(1000, 'x');
  EXPECT_EQ(t.write_stdin(data.data(), data.size()), EPIPE);  // and this process is still here
  t.close_stdin();
  EXPECT_EQ(t.write_stdin(data.data(), data.size()), EBADF);
}

TEST_F(ChildProcessTest, AMissingProgramIsASpawnErrorNamingIt) {
  try {
    spawn(dir_ / "no_such_program", {});
    FAIL() << "no exception";
  } catch (const SpawnError& e) {
    EXPECT_EQ(e.error(), ENOENT);
    EXPECT_NE(std::string(e.what()).find((dir_ / "no_such_program").string()), std::string::npos) << e.what();
  }
  std::ofstream(dir_ / "plain") << "#!/bin/sh\n";  // not executable
  try {
    spawn(dir_ / "plain", {});
    FAIL() << "no exception";
  } catch (const SpawnError& e) {
    EXPECT_EQ(e.error(), EACCES);
  }
}

TEST_F(ChildProcessTest, AnOutputThatCannotBeOpenedIsASpawnErrorNamingIt) {
  const fs::path out = dir_ / "no_such_dir" / "out.txt";
  try {
    spawn("/bin/true", {}, to_file(out));
    FAIL() << "no exception";
  } catch (const SpawnError& e) {
    EXPECT_EQ(e.error(), ENOENT);
    EXPECT_NE(std::string(e.what()).find("stdout " + out.string()), std::string::npos) << e.what();
  }
  SpawnOptions o;
  o.working_dir = dir_ / "no_such_dir";
  EXPECT_THROW(spawn("/bin/true", {}, o), SpawnError);
  o = SpawnOptions{};
  o.stdout_to = OutputSink::same_as_stdout();
  EXPECT_THROW(spawn("/bin/true", {}, o), std::invalid_argument);
}

TEST_F(ChildProcessTest, ABackgroundJobHasItsOwnGroupAndNoStdin) {
  const fs::path out = dir_ / "job.txt";
  // cat of /dev/null ends at once; its group id is its own pid.
  ChildProcess job = spawn("/bin/sh", {"-c", "cut -d' ' -f5 /proc/$$/stat; cat; echo end"}, background_job(out));
  const pid_t pid = job.pid();
  EXPECT_EQ(job.wait(), ChildExit::exited(0));
  EXPECT_EQ(contents(out), std::to_string(pid) + "\nend\n");
  EXPECT_NE(::getpgrp(), pid);
}

// Whether process `pid` has ended (gone, or a zombie nobody has reaped yet).
bool ended(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const std::size_t paren = line.rfind(')');
  return paren + 2 < line.size() && (line[paren + 2] == 'Z' || line[paren + 2] == 'X');
}

TEST_F(ChildProcessTest, TheParentDeathSignalEndsAChildWhoseParentDied) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {  // a parent that starts a long child, tells its pid, and dies
    SpawnOptions o;
    o.parent_death_signal = SIGTERM;
    const pid_t child = spawn("/bin/sleep", {"30"}, o).pid();
    [[maybe_unused]] const ssize_t n = ::write(fds[1], &child, sizeof child);
    ::_exit(0);
  }
  ::close(fds[1]);
  pid_t child = 0;
  ASSERT_EQ(::read(fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  ::close(fds[0]);
  int raw = 0;
  ASSERT_EQ(::waitpid(parent, &raw, 0), parent);
  EXPECT_EQ(ChildExit::from_wait_status(raw), ChildExit::exited(0));
  bool gone = false;
  for (int k = 0; k < 500 && !gone; ++k) {  // up to 5 s; sleep 30 would outlive that
    gone = ended(child);
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "sleep " << child << " outlived its parent";
  if (!gone) ::kill(child, SIGKILL);
}

}  // namespace
}  // namespace debrisbox
