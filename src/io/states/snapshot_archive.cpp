#include "io/states/snapshot_archive.h"

#include <algorithm>
#include <stdexcept>

namespace debrisbox {

namespace {

constexpr const char* kMagic = "debrisbox-frames-2";
constexpr std::uint8_t kFrameRecord = 1, kEndRecord = 0;

}  // namespace

SnapshotArchiveWriter::SnapshotArchiveWriter(std::filesystem::path path, std::string provenance)
    : file_(std::move(path)), provenance_(std::move(provenance)) {}

SnapshotArchiveWriter::SnapshotArchiveWriter(std::filesystem::path path, std::string provenance,
                                             const SnapshotArchivePoint& point,
                                             const std::vector<std::filesystem::path>& sources)
    : file_(std::move(path), point.file, sources), provenance_(std::move(provenance)), point_(point) {}

// The header goes with the first frame (it holds the walls, which the first frame brings).
void SnapshotArchiveWriter::header(const std::vector<FrameSegment>& walls) {
  record_.str(kMagic);
  record_.str(provenance_);
  record_.u64(walls.size());
  for (const FrameSegment& g : walls) {
    for (double v : {g.ax, g.ay, g.bx, g.by}) record_.f64(v);
  }
  point_.walls = walls.size();
}

void SnapshotArchiveWriter::append(const FrameSnapshot& s) {
  record_.clear();
  if (point_.frames == 0) header(s.segments);
  if (s.segments.size() != point_.walls) {
    throw std::runtime_error(file_.path().string() + ": frame at t = " + std::to_string(s.time) + " has " +
                             std::to_string(s.segments.size()) + " wall elements, the first had " +
                             std::to_string(point_.walls));
  }
  record_.u8(kFrameRecord);
  record_.f64(s.time);
  record_.u64(s.disks.size());
  for (const FrameDisk& d : s.disks) {
    for (double v : {d.x, d.y, d.r, d.vx, d.vy}) record_.f32(static_cast<float>(v));
    record_.u8(static_cast<std::uint8_t>(std::clamp(d.radius_class, 0, 255)));
  }
  std::uint64_t loaded = 0;
  for (const FrameSegment& g : s.segments) loaded += (g.fx != 0 || g.fy != 0) ? 1 : 0;
  record_.u64(loaded);
  for (std::size_t k = 0; k < s.segments.size(); ++k) {
    const FrameSegment& g = s.segments[k];
    if (g.fx == 0 && g.fy == 0) continue;
    record_.u32(static_cast<std::uint32_t>(k));
    record_.f32(static_cast<float>(g.fx));
    record_.f32(static_cast<float>(g.fy));
  }
  file_.write(record_.bytes());
  ++point_.frames;
  point_.file = file_.point();
}

SnapshotArchivePoint SnapshotArchiveWriter::sync() {
  file_.sync();
  return point_;
}

SnapshotArchivePoint SnapshotArchiveWriter::commit() {
  const SnapshotArchivePoint before_end = point_;
  record_.clear();
  if (point_.frames == 0) header({});
  record_.u8(kEndRecord);
  record_.u64(static_cast<std::uint64_t>(point_.frames));
  file_.write(record_.bytes());
  file_.commit();
  return before_end;
}

SnapshotArchiveReader::SnapshotArchiveReader(const std::filesystem::path& path)
    : path_(path), file_(path), in_(file_.bytes(), path.string()) {
  // A non-archive (or the older whole-run format) must fail here with a clear message, not as
  // "truncated" somewhere: check that the first u64, a string's length, is the magic's before reading it.
  const std::size_t magic_length = std::char_traits<char>::length(kMagic);
  const bool fits = in_.remaining() >= 8 + magic_length && BinaryReader(file_.bytes(), path.string()).u64() == magic_length;
  const std::string magic = fits ? in_.str() : "";
  if (magic != kMagic) {
    throw std::runtime_error(path.string() + ": not a snapshots file of this debrisbox (expected \"" + kMagic +
                             "\"" + (magic.empty() ? "" : ", found \"" + magic.substr(0, 40) + "\"") +
                             "); run the scene again to rewrite it");
  }
  provenance_ = in_.str();
  const std::uint64_t n = in_.u64();
  if (n > in_.remaining() / 32) throw std::runtime_error(path.string() + ": corrupt wall count");
  walls_.resize(static_cast<std::size_t>(n));
  for (FrameSegment& g : walls_) {
    g.ax = in_.f64();
    g.ay = in_.f64();
    g.bx = in_.f64();
    g.by = in_.f64();
  }
}

std::optional<FrameSnapshot> SnapshotArchiveReader::next() {
  if (done_) return std::nullopt;
  if (in_.at_end()) {
    throw std::runtime_error(path_.string() + ": cut short after " + std::to_string(frames_) +
                             " frames (the run that wrote it did not finish)");
  }
  const std::uint8_t tag = in_.u8();
  if (tag == kEndRecord) {
    const std::uint64_t count = in_.u64();
    if (count != static_cast<std::uint64_t>(frames_)) {
      throw std::runtime_error(path_.string() + ": the end record counts " + std::to_string(count) +
                               " frames, the file holds " + std::to_string(frames_));
    }
    if (!in_.at_end()) {
      throw std::runtime_error(path_.string() + ": " + std::to_string(in_.remaining()) +
                               " bytes after the end record (not written by debrisbox)");
    }
    done_ = true;
    return std::nullopt;
  }
  if (tag != kFrameRecord) {
    throw std::runtime_error(path_.string() + ": corrupt at byte " + std::to_string(in_.position() - 1));
  }
  FrameSnapshot s;
  s.time = in_.f64();
  const std::uint64_t disks = in_.u64();
  if (disks > in_.remaining() / 21) throw std::runtime_error(path_.string() + ": corrupt disk count");
  s.disks.resize(static_cast<std::size_t>(disks));
  for (FrameDisk& d : s.disks) {
    d.x = in_.f32();
    d.y = in_.f32();
    d.r = in_.f32();
    d.vx = in_.f32();
    d.vy = in_.f32();
    d.radius_class = in_.u8();
  }
  s.segments = walls_;
  const std::uint64_t loaded = in_.u64();
  if (loaded > walls_.size()) throw std::runtime_error(path_.string() + ": corrupt force count");
  for (std::uint64_t i = 0; i < loaded; ++i) {
    const std::uint32_t k = in_.u32();
    if (k >= walls_.size()) throw std::runtime_error(path_.string() + ": corrupt wall index");
    s.segments[k].fx = in_.f32();
    s.segments[k].fy = in_.f32();
  }
  ++frames_;
  return s;
}

}  // namespace debrisbox
