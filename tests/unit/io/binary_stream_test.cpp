// Little-endian binary encoding (src/io/binary_stream.h): bit-exact round trips, the fixed layout, and
// errors with the offset instead of crashes or huge allocations on cut or corrupt data.
#include "io/binary_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace debrisbox {
namespace {

std::uint64_t bits_of(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

double from_bits(std::uint64_t bits) {
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST(BinaryStream, RoundTripsScalarsBitExactly) {
  const std::vector<double> doubles = {
      0.0, -0.0, 1.0 / 3.0, -1e308, std::numeric_limits<double>::denorm_min(),
      -std::numeric_limits<double>::denorm_min() * 12345.0,
      std::numeric_limits<double>::infinity(), from_bits(0x7ff8000000000123ull),  // NaN payload
      from_bits(0xfff0000000000001ull)};                                          // signalling NaN
  const std::vector<float> floats = {0.0f, -0.0f, 1.0f / 3.0f, std::numeric_limits<float>::denorm_min(),
                                     -std::numeric_limits<float>::infinity()};
  BinaryWriter w;
  w.u8(0xab);
  w.u32(0xdeadbeefu);
  w.i32(-123456);
  w.u64(0x0123456789abcdefull);
  for (double d : doubles) w.f64(d);
  for (float f : floats) w.f32(f);
  w.str("hello\0world");
  w.str("");

  BinaryReader r(w.bytes(), "test.ckpt");
  EXPECT_EQ(r.u8(), 0xab);
  EXPECT_EQ(r.u32(), 0xdeadbeefu);
  EXPECT_EQ(r.i32(), -123456);
  EXPECT_EQ(r.u64(), 0x0123456789abcdefull);
  for (double d : doubles) {
    const double back = r.f64();
    EXPECT_EQ(std::memcmp(&back, &d, sizeof d), 0) << std::hex << bits_of(d);
  }
  for (float f : floats) {
    const float back = r.f32();
    EXPECT_EQ(std::memcmp(&back, &f, sizeof f), 0) << f;
  }
  EXPECT_EQ(r.str(), "hello");  // a const char* literal stops at the NUL
  EXPECT_EQ(r.str(), "");
  EXPECT_TRUE(r.at_end());
}

TEST(BinaryStream, LayoutIsLittleEndian) {
  BinaryWriter w;
  w.u32(0x04030201u);
  w.f64(1.0);  // 0x3ff0000000000000
  EXPECT_EQ(w.bytes(), std::string("\x01\x02\x03\x04\0\0\0\0\0\0\xf0\x3f", 12));
}

TEST(BinaryStream, RoundTripsVectors) {
  const std::vector<double> doubles = {-0.0, 2.5, std::nan("7")};
  const std::vector<std::int32_t> ints = {-1, 0, 2147483647, -2147483647 - 1};
  const std::vector<std::uint8_t> bytes = {0, 1, 255};
  BinaryWriter w;
  w.vec(doubles);
  w.vec(ints);
  w.vec(bytes);
  w.vec(std::vector<double>{});
  w.str(std::string("with\0nul", 8));

  BinaryReader r(w.bytes(), "test.ckpt");
  const auto doubles_back = r.vec<double>();
  ASSERT_EQ(doubles_back.size(), doubles.size());
  EXPECT_EQ(std::memcmp(doubles_back.data(), doubles.data(), sizeof(double) * doubles.size()), 0);
  EXPECT_EQ(r.vec<std::int32_t>(), ints);
  EXPECT_EQ(r.vec<std::uint8_t>(), bytes);
  EXPECT_TRUE(r.vec<double>().empty());
  EXPECT_EQ(r.str(), std::string("with\0nul", 8));
  EXPECT_TRUE(r.at_end());
}

void expect_truncated(const std::function<void()>& read, const std::string& message) {
  try {
    read();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(BinaryStream, TruncatedDataThrowsWithOffset) {
  BinaryWriter w;
  w.u32(7);
  w.f64(1.5);
  const std::string cut = w.bytes().substr(0, 10);  // the double is cut after 6 of 8 bytes
  BinaryReader r(cut, "run/checkpoint.bin");
  EXPECT_EQ(r.u32(), 7u);
  expect_truncated([&] { r.f64(); }, "run/checkpoint.bin: truncated or corrupt at byte 4");
}

TEST(BinaryStream, CorruptLengthsThrowInsteadOfAllocating) {
  BinaryWriter w;
  w.u64(std::numeric_limits<std::uint64_t>::max());  // absurd length, no data behind it
  BinaryReader strings(w.bytes(), "s.bin");
  expect_truncated([&] { strings.str(); }, "s.bin: truncated or corrupt at byte 0");
  BinaryReader vectors(w.bytes(), "v.bin");
  expect_truncated([&] { vectors.vec<double>(); }, "v.bin: truncated or corrupt at byte 0");
  BinaryReader empty("", "e.bin");
  expect_truncated([&] { empty.u8(); }, "e.bin: truncated or corrupt at byte 0");
}

}  // namespace
}  // namespace debrisbox
