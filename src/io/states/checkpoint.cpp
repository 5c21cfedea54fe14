#include "io/states/checkpoint.h"

#include <stdexcept>

#include "io/atomic_file.h"
#include "io/binary_stream.h"
#include "version.h"

namespace debrisbox {

namespace {
constexpr std::string_view kMagic = "debrisbox-checkpoint";
constexpr std::uint32_t kFormat = 4;
}  // namespace

const std::string* Checkpoint::observer(std::string_view name) const {
  for (const ObserverState& o : observers) {
    if (o.name == name) return &o.bytes;
  }
  return nullptr;
}

std::string encode_checkpoint(const Checkpoint& c) {
  BinaryWriter w;
  w.str(kMagic);
  w.u32(kFormat);
  w.str(c.program_version);
  w.str(c.scene_name);
  w.str(c.scene_hash);
  w.f64(c.dt);
  w.f64(c.time_origin);
  w.u64(static_cast<std::uint64_t>(c.steps));
  w.u64(static_cast<std::uint64_t>(c.removed));
  w.u64(c.segment_count);
  for (const auto* v : {&c.x, &c.y, &c.vx, &c.vy, &c.angle, &c.omega, &c.radius}) w.vec(*v);
  w.vec(c.fixed);
  w.vec(c.alive);
  for (const auto* v : {&c.vx_step, &c.vy_step, &c.omega_step}) w.vec(*v);
  w.u64(c.pairs.size());
  for (const PairHistory& p : c.pairs) {
    w.i32(p.i);
    w.i32(p.j);
    w.f64(p.shear);
    w.f64(p.fn);
    w.f64(p.fs);
  }
  w.u64(c.walls.size());
  for (const WallHistory& h : c.walls) {
    w.i32(h.i);
    w.i32(h.seg);
    w.f64(h.shear);
    w.f64(h.fn);
    w.f64(h.fs);
  }
  w.u64(c.observers.size());
  for (const ObserverState& o : c.observers) {
    w.str(o.name);
    w.str(o.bytes);
  }
  return w.bytes();
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& source) {
  BinaryReader r(bytes, source);
  // Any other file must be named as such, not reported as "truncated" somewhere: look at the magic's length
  // before reading it as a string.
  const bool magic_fits = r.remaining() >= 8 + kMagic.size() && BinaryReader(bytes, source).u64() == kMagic.size();
  if (!magic_fits || r.str() != kMagic) throw std::runtime_error(source + ": not a debrisbox checkpoint");
  const std::uint32_t format = r.u32();
  if (format != kFormat) {
    // 1: no observer state; 2: an energy ledger without the rolling-resistance term; 3: no velocity at the step.
    const std::string why = format < kFormat ? " (an older debrisbox's, without all the state a resume needs)"
                                             : " (a newer debrisbox's)";
    throw std::runtime_error(source + ": checkpoint format " + std::to_string(format) + why + ", this program (" +
                             kVersion + ") reads format " + std::to_string(kFormat) + " only: run the scene again");
  }
  Checkpoint c;
  c.program_version = r.str();
  c.scene_name = r.str();
  c.scene_hash = r.str();
  c.dt = r.f64();
  c.time_origin = r.f64();
  c.steps = static_cast<std::int64_t>(r.u64());
  c.removed = static_cast<std::int64_t>(r.u64());
  c.segment_count = r.u64();
  for (auto* v : {&c.x, &c.y, &c.vx, &c.vy, &c.angle, &c.omega, &c.radius}) *v = r.vec<double>();
  c.fixed = r.vec<std::uint8_t>();
  c.alive = r.vec<std::uint8_t>();
  const std::size_t n = c.x.size();
  for (const auto* v : {&c.y, &c.vx, &c.vy, &c.angle, &c.omega, &c.radius}) {
    if (v->size() != n) throw std::runtime_error(source + ": inconsistent particle arrays");
  }
  if (c.fixed.size() != n || c.alive.size() != n) throw std::runtime_error(source + ": inconsistent particle arrays");
  for (auto* v : {&c.vx_step, &c.vy_step, &c.omega_step}) {
    *v = r.vec<double>();
    if (!v->empty() && v->size() != n) throw std::runtime_error(source + ": inconsistent particle arrays");
  }
  const auto check_id = [&](std::int32_t id, std::uint64_t bound) {
    if (id < 0 || static_cast<std::uint64_t>(id) >= bound) throw std::runtime_error(source + ": contact names a missing id");
  };
  const auto count = [&](std::size_t record_bytes) {
    const std::uint64_t k = r.u64();
    if (k > r.remaining() / record_bytes) throw std::runtime_error(source + ": truncated or corrupt contact list");
    return static_cast<std::size_t>(k);
  };
  c.pairs.resize(count(32));
  for (PairHistory& p : c.pairs) {
    p.i = r.i32();
    p.j = r.i32();
    p.shear = r.f64();
    p.fn = r.f64();
    p.fs = r.f64();
    check_id(p.i, n);
    check_id(p.j, n);
  }
  c.walls.resize(count(32));
  for (WallHistory& h : c.walls) {
    h.i = r.i32();
    h.seg = r.i32();
    h.shear = r.f64();
    h.fn = r.f64();
    h.fs = r.f64();
    check_id(h.i, n);
    check_id(h.seg, c.segment_count);
  }
  c.observers.resize(count(16));
  for (ObserverState& o : c.observers) {
    o.name = r.str();
    o.bytes = r.str();
  }
  if (!r.at_end()) throw std::runtime_error(source + ": trailing bytes after the checkpoint");
  return c;
}

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  write_file_atomically(path, encode_checkpoint(c));
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  return decode_checkpoint(read_file(path), path.string());
}

}  // namespace debrisbox
