#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "io/binary_stream.h"
#include "io/content_hash.h"
#include "io/mapped_file.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("debrisbox_io_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> entries(const fs::path& directory) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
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

TEST_F(AtomicFileTest, MappedFileShowsTheBytes) {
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

TEST_F(AtomicFileTest, ReadingMissingFileNamesThePath) {
  const fs::path missing = dir_ / "missing.txt";
  try {
    read_file(missing);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

TEST(ContentHash, MatchesPublishedFnv1a64Vectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(ContentHash, SeedContinuesAStream) {
  EXPECT_EQ(fnv1a64("bar", fnv1a64("foo")), fnv1a64("foobar"));
}

TEST(ContentHash, HashesHighBytesAsUnsigned) {
  // 0xff must be xored in as 255, not as a sign-extended -1.
  const std::uint64_t expected = (0xcbf29ce484222325ull ^ 0xffull) * 1099511628211ull;
  EXPECT_EQ(fnv1a64("\xff"), expected);
}

TEST(ContentHash, Hex16IsZeroPaddedLowercase) {
  EXPECT_EQ(hex16(0), "0000000000000000");
  EXPECT_EQ(hex16(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
  EXPECT_EQ(hex16(0xabcull), "0000000000000abc");
}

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
