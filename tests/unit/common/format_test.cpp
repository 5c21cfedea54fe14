// Numbers as text (src/common/format.h): a printf format for one double (never cut short), the exact spelling that
// reads back bit for bit, a finite number or a stand-in, and numbers in messages with NaN and the infinities spelled
// out.
#include "common/format.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace debrisbox {
namespace {

TEST(Format, ADoubleThroughAPrintfFormat) {
  EXPECT_EQ(format_double(0.1), "0.1") << "%.6g by default";
  EXPECT_EQ(format_double(1234567.0), "1.23457e+06");
  EXPECT_EQ(format_double(0.1, "%.17g"), "0.10000000000000001");
  EXPECT_EQ(format_double(2.5, "%.3f"), "2.500");
}

TEST(Format, ALongTextIsNeverCutShort) {
  const double huge = std::stod("1e300");  // not a constant the compiler would check against the 64-byte buffer
  const std::string big = format_double(huge, "%.6f");
  EXPECT_EQ(big.size(), 301u + 7u) << "301 digits, the point and six decimals";
  EXPECT_EQ(big.substr(big.size() - 7), ".000000");
}

TEST(Format, ExactNumbersReadBackBitForBit) {
  EXPECT_EQ(format_exact(0.1), "0.10000000000000001");
  for (double v : {0.1, 1.0 / 3.0, 9.81, -2.5e-300, 1e300}) EXPECT_EQ(std::stod(format_exact(v)), v) << v;
  EXPECT_EQ(format_finite_or(2.5, "%.2f", "-"), "2.50");
  EXPECT_EQ(format_finite_or(std::numeric_limits<double>::quiet_NaN(), "%.2f", "NaN"), "NaN");
  EXPECT_EQ(format_finite_or(std::numeric_limits<double>::infinity(), "%.2f", "-"), "-");
}

TEST(Format, NumbersInMessagesSpellOutWhatIsNoNumber) {
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "NaN");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "infinity");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-infinity");
  EXPECT_EQ(format_number(2.5e-4), "0.00025");
}

}  // namespace
}  // namespace debrisbox
