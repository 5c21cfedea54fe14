// Numbers as text (src/common/format.h): a printf format for one double, and numbers in messages with NaN and the
// infinities spelled out.
#include "common/format.h"

#include <gtest/gtest.h>

#include <limits>

namespace debrisbox {
namespace {

TEST(Format, ADoubleThroughAPrintfFormat) {
  EXPECT_EQ(format_double(0.1), "0.1") << "%.6g by default";
  EXPECT_EQ(format_double(1234567.0), "1.23457e+06");
  EXPECT_EQ(format_double(0.1, "%.17g"), "0.10000000000000001");
  EXPECT_EQ(format_double(2.5, "%.3f"), "2.500");
}

TEST(Format, NumbersInMessagesSpellOutWhatIsNoNumber) {
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "NaN");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "infinity");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-infinity");
  EXPECT_EQ(format_number(2.5e-4), "0.00025");
}

}  // namespace
}  // namespace debrisbox
