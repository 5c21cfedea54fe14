// Little-endian binary encoding for checkpoints. The byte layout is fixed (independent of the
// host's endianness), and doubles are stored bit for bit, so a checkpoint written on one machine
// resumes bit-identically on another.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace debrisbox {

// The element types that vec() can store.
template <class T>
concept BinaryElement = std::is_same_v<T, double> || std::is_same_v<T, std::int32_t> ||
                        std::is_same_v<T, std::uint8_t>;

class BinaryWriter {
 public:
  void u8(std::uint8_t value);
  void u32(std::uint32_t value);
  void i32(std::int32_t value);  // two's complement, as u32
  void u64(std::uint64_t value);
  void f64(double value);        // the IEEE-754 bits, so -0.0, denormals and NaN payloads survive
  void f32(float value);         // likewise, single precision
  void str(std::string_view text);  // u64 length, then the bytes

  // u64 element count, then the elements.
  template <BinaryElement T>
  void vec(const std::vector<T>& values) {
    u64(values.size());
    for (T value : values) put(value);
  }

  const std::string& bytes() const { return bytes_; }
  void clear() { bytes_.clear(); }  // keeps the capacity, for writers that flush record by record

 private:
  void put(double value) { f64(value); }
  void put(std::int32_t value) { i32(value); }
  void put(std::uint8_t value) { u8(value); }
  void little_endian(std::uint64_t value, int byte_count);

  std::string bytes_;
};

// Reads what BinaryWriter wrote, in the same order. Every read throws
// std::runtime_error("<source>: truncated or corrupt at byte N") when the data runs out, N being
// the offset where that read started. `data` must outlive the reader.
class BinaryReader {
 public:
  BinaryReader(std::string_view data, std::string source_name);

  std::uint8_t u8();
  std::uint32_t u32();
  std::int32_t i32();
  std::uint64_t u64();
  double f64();
  float f32();
  std::string str();

  template <BinaryElement T>
  std::vector<T> vec() {
    const std::size_t start = position_;
    const std::uint64_t count = u64();
    // A corrupt count must not turn into a huge allocation: check it against what is left.
    if (count > remaining() / sizeof(T)) fail(start);
    std::vector<T> values;
    values.reserve(static_cast<std::size_t>(count));
    for (std::uint64_t i = 0; i < count; ++i) values.push_back(get<T>());
    return values;
  }

  std::size_t position() const { return position_; }
  std::size_t remaining() const { return data_.size() - position_; }
  bool at_end() const { return position_ == data_.size(); }

 private:
  template <class T>
  T get() {
    if constexpr (std::is_same_v<T, double>) return f64();
    if constexpr (std::is_same_v<T, std::int32_t>) return i32();
    if constexpr (std::is_same_v<T, std::uint8_t>) return u8();
  }
  std::uint64_t little_endian(std::size_t byte_count);
  [[noreturn]] void fail(std::size_t at) const;

  std::string_view data_;
  std::string source_;
  std::size_t position_ = 0;
};

}  // namespace debrisbox
