#include "io/binary_stream.h"

#include <cstring>
#include <stdexcept>

namespace debrisbox {

void BinaryWriter::little_endian(std::uint64_t value, int byte_count) {
  for (int i = 0; i < byte_count; ++i) {
    bytes_.push_back(static_cast<char>(value & 0xffu));
    value >>= 8;
  }
}

void BinaryWriter::u8(std::uint8_t value) { little_endian(value, 1); }
void BinaryWriter::u32(std::uint32_t value) { little_endian(value, 4); }
void BinaryWriter::i32(std::int32_t value) { u32(static_cast<std::uint32_t>(value)); }
void BinaryWriter::u64(std::uint64_t value) { little_endian(value, 8); }

void BinaryWriter::f64(double value) {
  static_assert(sizeof(double) == sizeof(std::uint64_t));
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  u64(bits);
}

void BinaryWriter::f32(float value) {
  static_assert(sizeof(float) == sizeof(std::uint32_t));
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  u32(bits);
}

void BinaryWriter::str(std::string_view text) {
  u64(text.size());
  bytes_.append(text);
}

BinaryReader::BinaryReader(std::string_view data, std::string source_name)
    : data_(data), source_(std::move(source_name)) {}

void BinaryReader::fail(std::size_t at) const {
  throw std::runtime_error(source_ + ": truncated or corrupt at byte " + std::to_string(at));
}

std::uint64_t BinaryReader::little_endian(std::size_t byte_count) {
  if (remaining() < byte_count) fail(position_);
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < byte_count; ++i) {
    const auto byte = static_cast<unsigned char>(data_[position_ + i]);
    value |= static_cast<std::uint64_t>(byte) << (8 * i);
  }
  position_ += byte_count;
  return value;
}

std::uint8_t BinaryReader::u8() { return static_cast<std::uint8_t>(little_endian(1)); }
std::uint32_t BinaryReader::u32() { return static_cast<std::uint32_t>(little_endian(4)); }
std::int32_t BinaryReader::i32() { return static_cast<std::int32_t>(u32()); }
std::uint64_t BinaryReader::u64() { return little_endian(8); }

float BinaryReader::f32() {
  const std::uint32_t bits = u32();
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

double BinaryReader::f64() {
  const std::uint64_t bits = u64();
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::string BinaryReader::str() {
  const std::size_t start = position_;
  const std::uint64_t length = u64();
  if (length > remaining()) fail(start);
  std::string text(data_.substr(position_, static_cast<std::size_t>(length)));
  position_ += static_cast<std::size_t>(length);
  return text;
}

}  // namespace debrisbox
