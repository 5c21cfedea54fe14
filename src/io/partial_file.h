// A file built by appending over a whole run that survives the run being killed, so that a resumed run can
// continue it: it is written under a hidden partial name beside its final one (`.NAME.partial`), and only
// commit() gives it the final name (a killed run never leaves half a file under a final name).
//
// point() is where the file could be continued from: its length and the FNV-1a hash of its bytes. A
// checkpoint stores it; the resumed run reopens the file at that point after checking the hash, either
// from the partial file itself (the killed run's) or from the committed file of a run that finished (its
// first bytes are the same), and cuts whatever was written after the point.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "io/content_hash.h"

namespace debrisbox {

struct ResumePoint {
  std::uint64_t length = 0;
  std::uint64_t hash = kFnv1a64OffsetBasis;  // FNV-1a of the first `length` bytes
};

class PartialFile {
 public:
  // A new, empty partial file for `final_path` (replacing one an earlier run left).
  explicit PartialFile(std::filesystem::path final_path);
  // Continues at `point` from the first of `sources` whose first point.length bytes hash to point.hash
  // (the bytes are copied unless the source is this file's own partial file, which is cut at the point).
  // Throws std::runtime_error saying what each source held when none matches.
  PartialFile(std::filesystem::path final_path, const ResumePoint& point,
              const std::vector<std::filesystem::path>& sources);
  // Closes the file and leaves it under its partial name, for a later resume.
  ~PartialFile();
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;

  void write(std::string_view bytes);
  ResumePoint point() const { return point_; }
  // Makes what has been written durable (fsync), so that point() survives a crash of the machine.
  void sync();
  // fsync, then the final name. The partial file is gone; nothing may be written after.
  void commit();

  const std::filesystem::path& path() const { return final_; }
  static std::filesystem::path partial_path(const std::filesystem::path& final_path);

 private:
  std::filesystem::path final_, partial_;
  int fd_ = -1;
  ResumePoint point_;
};

}  // namespace debrisbox
