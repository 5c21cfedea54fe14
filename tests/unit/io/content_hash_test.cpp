// 64-bit FNV-1a and its hex form (src/io/content_hash.h).
#include "io/content_hash.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace debrisbox {
namespace {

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

}  // namespace
}  // namespace debrisbox
