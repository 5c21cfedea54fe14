// SIGINT and SIGTERM during a run (src/app/run/interrupt.h): the guard notes the signal instead of ending the
// process, a new guard starts with none noted, and the handlers before it are back once it is gone.
#include "app/run/interrupt.h"

#include <gtest/gtest.h>

#include <csignal>

namespace debrisbox {
namespace {

void (*handler_of(int signal))(int) {
  struct sigaction now {};
  sigaction(signal, nullptr, &now);
  return now.sa_handler;
}

TEST(Interrupt, TheGuardNotesTheSignalAndANewGuardStartsWithNone) {
  {
    const InterruptGuard guard;
    EXPECT_EQ(interrupt_signal(), 0);
    std::raise(SIGTERM);
    EXPECT_EQ(interrupt_signal(), SIGTERM) << "noted, the process goes on";
  }
  {
    const InterruptGuard guard;
    EXPECT_EQ(interrupt_signal(), 0);
    std::raise(SIGINT);
    EXPECT_EQ(interrupt_signal(), SIGINT);
  }
  const InterruptGuard reset;  // the tests after this one start with nothing noted
  EXPECT_EQ(interrupt_signal(), 0);
}

TEST(Interrupt, ThePreviousHandlersAreBackAfterTheGuard) {
  const auto int_before = handler_of(SIGINT), term_before = handler_of(SIGTERM);
  {
    const InterruptGuard guard;
    EXPECT_NE(handler_of(SIGINT), int_before);
    EXPECT_NE(handler_of(SIGTERM), term_before);
  }
  EXPECT_EQ(handler_of(SIGINT), int_before);
  EXPECT_EQ(handler_of(SIGTERM), term_before);
}

TEST(Interrupt, TheHandlerIsResetAfterTheFirstSignalSoASecondEndsTheProcess) {
  {
    const InterruptGuard guard;
    std::raise(SIGTERM);
    EXPECT_EQ(handler_of(SIGTERM), SIG_DFL) << "SA_RESETHAND";
  }
  const InterruptGuard reset;  // after, not within, the first: a guard restores the handlers it found
}

}  // namespace
}  // namespace debrisbox
