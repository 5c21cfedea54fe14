// snapshots.bin: every frame of a run as the renderer saw it, so that `debrisbox render` can draw the run
// again with other views or colours without simulating. Written while the run goes, one frame at a time
// (memory stays bounded however long the run), as `.snapshots.bin.partial` (io/partial_file.h), and given
// its name at the end. A checkpoint records the point reached (frames, bytes, hash): a resumed run continues
// the file from there.
//
// Format "debrisbox-frames-2", little-endian (io/binary_stream.h):
//   str magic, str provenance (program version and scene),
//   u64 wall elements, then per element f64 ax, ay, bx, by (walls do not move: stored once),
//   records: u8 1 = a frame: f64 time, u64 disks, per disk f32 x, y, r, vx, vy and u8 radius class,
//                             u64 loaded elements, per element u32 index and f32 fx, fy (N/m);
//            u8 0 = the end: u64 frame count.
// Single precision is plenty for drawing (a 1000 m domain to 0.1 mm) and halves the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/binary_stream.h"
#include "io/mapped_file.h"
#include "io/partial_file.h"
#include "io/states/frame_snapshot.h"

namespace debrisbox {

// Where a snapshots file can be continued from.
struct SnapshotArchivePoint {
  std::int64_t frames = 0;
  std::uint64_t walls = 0;  // wall elements (fixed by the first frame)
  ResumePoint file;         // bytes written so far (no end record)
};

class SnapshotArchiveWriter {
 public:
  SnapshotArchiveWriter(std::filesystem::path path, std::string provenance);
  // Continues at `point` from the first of `sources` (partial or finished snapshots files) that holds it;
  // throws std::runtime_error saying what each held when none does.
  SnapshotArchiveWriter(std::filesystem::path path, std::string provenance, const SnapshotArchivePoint& point,
                        const std::vector<std::filesystem::path>& sources);
  // The first frame fixes the wall elements; a later frame with other elements is refused
  // (std::runtime_error). Not thread-safe: one thread appends.
  void append(const FrameSnapshot& frame);
  // What has been appended so far, made durable (for a checkpoint).
  SnapshotArchivePoint sync();
  // Writes the end record and moves the file into place; returns the point before the end record.
  SnapshotArchivePoint commit();
  std::int64_t frames() const { return point_.frames; }

 private:
  void header(const std::vector<FrameSegment>& walls);

  PartialFile file_;
  std::string provenance_;
  BinaryWriter record_;
  SnapshotArchivePoint point_;
};

class SnapshotArchiveReader {
 public:
  // Throws std::runtime_error naming the file when it is missing or not a snapshots file.
  explicit SnapshotArchiveReader(const std::filesystem::path& path);
  const std::string& provenance() const { return provenance_; }
  // The next frame, or nothing at the end. A file cut short (no end record) or corrupt throws.
  std::optional<FrameSnapshot> next();

 private:
  std::filesystem::path path_;
  MappedFile file_;
  BinaryReader in_;
  std::string provenance_;
  std::vector<FrameSegment> walls_;
  std::int64_t frames_ = 0;
  bool done_ = false;
};

}  // namespace debrisbox
