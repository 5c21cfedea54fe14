// Content hashes for identifying scenes and outputs (not for security).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace debrisbox {

inline constexpr std::uint64_t kFnv1a64OffsetBasis = 14695981039346656037ull;

// 64-bit FNV-1a. Pass a previous result as `seed` to hash several pieces as one stream.
std::uint64_t fnv1a64(std::string_view data, std::uint64_t seed = kFnv1a64OffsetBasis);

// 16 lowercase hex digits, zero-padded, most significant first.
std::string hex16(std::uint64_t value);

}  // namespace debrisbox
