// A file mapped read-only into memory: its bytes as a string_view without reading it all in (the pages
// come in as they are touched), for files that may be larger than is sensible to copy (snapshots.bin).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace debrisbox {

class MappedFile {
 public:
  // Throws std::runtime_error naming the path when it cannot be opened or mapped.
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace debrisbox
