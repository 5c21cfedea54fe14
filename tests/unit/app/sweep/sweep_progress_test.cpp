// The progress of a sweep (src/app/sweep/sweep_progress.h): durations as people read them, and, off a terminal,
// one line per finished run with the counts and the time left; silent with --quiet.
#include "app/sweep/sweep_progress.h"

#include <gtest/gtest.h>

#include <memory>

#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using test_support::stderr_of;

TEST(SweepProgress, DurationsAreSecondsMinutesOrHours) {
  EXPECT_EQ(format_duration(0), "0 s");
  EXPECT_EQ(format_duration(-3), "0 s");
  EXPECT_EQ(format_duration(59.4), "59 s");
  EXPECT_EQ(format_duration(59.6), "1 min 00 s");
  EXPECT_EQ(format_duration(185), "3 min 05 s");
  EXPECT_EQ(format_duration(3599), "59 min 59 s");
  EXPECT_EQ(format_duration(3600), "1 h 00 min");
  EXPECT_EQ(format_duration(7625), "2 h 07 min");
}

TEST(SweepProgress, OffATerminalEachFinishedRunIsOneLine) {
  std::unique_ptr<SweepProgress> p;
  int unused = 0;
  const std::string out = stderr_of(unused, [&] {
    p = std::make_unique<SweepProgress>(3, true);  // stderr is a file here, not a terminal
    p->tick(2);
    p->finished("run-000", 0, false, 2);
    p->finished("run-001", 3, true, 1);
    p->finished("run-002", 0, false, 0);
    p->close();
    return 0;
  });
  EXPECT_EQ(out,
            "run-000: exit 0; sweep: 1/3 runs done, 0 failed, 2 running, 0 s elapsed, about 0 s left\n"
            "run-001: exit 3; sweep: 2/3 runs done, 1 failed, 1 running, 0 s elapsed, about 0 s left\n"
            "run-002: exit 0; sweep: 3/3 runs done, 1 failed, 0 s elapsed\n");
  EXPECT_EQ(p->failures(), 1u);
}

TEST(SweepProgress, QuietItCountsButPrintsNothing) {
  std::unique_ptr<SweepProgress> p;
  int unused = 0;
  EXPECT_EQ(stderr_of(unused, [&] {
              p = std::make_unique<SweepProgress>(2, false);
              p->finished("run-000", 1, true, 0);
              p->close();
              return 0;
            }),
            "");
  EXPECT_EQ(p->failures(), 1u);
}

}  // namespace
}  // namespace debrisbox
