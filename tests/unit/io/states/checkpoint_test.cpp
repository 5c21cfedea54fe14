// Checkpoints (src/io/states/checkpoint.h) of a real simulation: the round trip is exact, and every damaged file
// is refused with std::runtime_error naming its source: cut at any byte, a count or an id overwritten,
// any single byte flipped, a foreign magic, an older or newer format, bytes after the end. Nothing may crash,
// throw anything else (std::bad_alloc, std::length_error from a huge count) or read out of bounds.
#include "io/states/checkpoint.h"
#include "sim/checkpoint_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/chain/scene_plan.h"
#include "io/atomic_file.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"
#include "unit/support/temp_dir.h"
#include "version.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

// A simulation with pair and wall histories, a fixed disk and a removed one, stepped a few times.
std::unique_ptr<Simulation> small_simulation() {
  const Scene scene = load_scene_text(R"({
    "particles": {"list": [{"position": [0, 0.5], "radius": 0.1}, {"position": [0.5, 0.5], "radius": 0.1},
                           {"position": [-1, 0.1], "radius": 0.1, "fixed": true},
                           {"position": [3, 3], "radius": 0.15}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 2}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 10}})",
                                      "ckpt.json");
  ParticleState s = initial_state(scene);
  s.y[0] = 0.099;  // 1 mm into the floor, sliding
  s.vx[0] = 0.5;
  s.x[1] = 0.195;  // 5 mm into #0, spinning
  s.y[1] = 0.099;
  s.vx[1] = -0.5;
  s.omega[1] = 3.0;
  auto sim = make_simulation(scene, s, 1.25, 40);
  for (int k = 0; k < 5; ++k) sim->step();
  sim->remove_outside({-2, -2}, {2, 2});  // #3 leaves
  return sim;
}

Checkpoint real_checkpoint() {
  const auto sim = small_simulation();
  Checkpoint c = make_checkpoint(*sim, "box", "0123456789abcdef");
  c.observers.push_back({"series", std::string("row\0data\xff", 9)});
  c.observers.push_back({"wall_probe:gate", std::string(40, 'p')});
  return c;
}

// Byte offsets of the fields of an encoded checkpoint, from the format in checkpoint.h.
struct Layout {
  std::size_t format = 0, version = 0, name = 0, hash = 0, segment_count = 0;
  std::size_t arrays[12] = {};  // the counts of x y vx vy angle omega radius fixed alive vx_step vy_step omega_step
  std::size_t pairs = 0, walls = 0, observers = 0;
  std::vector<std::size_t> observer_lengths;  // name and bytes length fields
  std::size_t end = 0;
};

Layout layout(const Checkpoint& c) {
  Layout l;
  std::size_t o = 8 + 20;  // magic
  l.format = o;
  o += 4;
  l.version = o;
  o += 8 + c.program_version.size();
  l.name = o;
  o += 8 + c.scene_name.size();
  l.hash = o;
  o += 8 + c.scene_hash.size();
  o += 8 + 8 + 8 + 8;  // dt, time origin, steps, removed
  l.segment_count = o;
  o += 8;
  const std::size_t n = c.x.size();
  for (int k = 0; k < 12; ++k) {
    l.arrays[k] = o;
    o += 8 + (k < 7 || k > 8 ? 8 * n : n);
  }
  l.pairs = o;
  o += 8 + 32 * c.pairs.size();  // i32 i, j, f64 shear, fn, fs
  l.walls = o;
  o += 8 + 32 * c.walls.size();
  l.observers = o;
  o += 8;
  for (const ObserverState& s : c.observers) {
    l.observer_lengths.push_back(o);
    o += 8 + s.name.size();
    l.observer_lengths.push_back(o);
    o += 8 + s.bytes.size();
  }
  l.end = o;
  return l;
}

std::uint64_t get_u64(const std::string& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}
void put_u64(std::string& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xff);
}
void put_u32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xff);
}

// The message of the std::runtime_error that decoding `bytes` throws, or a failure.
std::string refusal(const std::string& bytes, const std::string& source = "run/x.ckpt") {
  try {
    decode_checkpoint(bytes, source);
  } catch (const std::runtime_error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a std::runtime_error: " << e.what();
    return "";
  }
  ADD_FAILURE() << "decoded a damaged checkpoint";
  return "";
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0);
}

TEST(Checkpoint, RealCheckpointRoundTripsExactly) {
  const Checkpoint c = real_checkpoint();
  // The simulation gave it something to carry.
  ASSERT_EQ(c.x.size(), 4u);
  ASSERT_FALSE(c.pairs.empty());
  ASSERT_FALSE(c.walls.empty());
  EXPECT_EQ(c.removed, 1);
  EXPECT_EQ(c.alive[3], 0);
  EXPECT_EQ(c.fixed[2], 1);
  EXPECT_EQ(c.steps, 45);
  EXPECT_EQ(c.program_version, kVersion);
  EXPECT_EQ(c.segment_count, 5u);
  EXPECT_DOUBLE_EQ(c.time(), 1.25 + 45 * 1e-4);

  const std::string bytes = encode_checkpoint(c);
  EXPECT_EQ(layout(c).end, bytes.size());
  const Checkpoint d = decode_checkpoint(bytes, "x.ckpt");
  EXPECT_EQ(d.program_version, c.program_version);
  EXPECT_EQ(d.scene_name, "box");
  EXPECT_EQ(d.scene_hash, "0123456789abcdef");
  EXPECT_EQ(d.dt, c.dt);
  EXPECT_EQ(d.time_origin, 1.25);
  EXPECT_EQ(d.steps, c.steps);
  EXPECT_EQ(d.removed, c.removed);
  EXPECT_EQ(d.segment_count, c.segment_count);
  for (auto [a, b] : {std::pair{&c.x, &d.x}, {&c.y, &d.y}, {&c.vx, &d.vx}, {&c.vy, &d.vy}, {&c.angle, &d.angle},
                      {&c.omega, &d.omega}, {&c.radius, &d.radius}}) {
    expect_same_bits(*a, *b);
  }
  EXPECT_EQ(d.fixed, c.fixed);
  EXPECT_EQ(d.alive, c.alive);
  ASSERT_EQ(d.pairs.size(), c.pairs.size());
  for (std::size_t k = 0; k < c.pairs.size(); ++k) {
    EXPECT_EQ(d.pairs[k].i, c.pairs[k].i);
    EXPECT_EQ(d.pairs[k].j, c.pairs[k].j);
    EXPECT_EQ(d.pairs[k].shear, c.pairs[k].shear);
    EXPECT_EQ(d.pairs[k].fn, c.pairs[k].fn);
    EXPECT_EQ(d.pairs[k].fs, c.pairs[k].fs);
    EXPECT_GT(c.pairs[k].fn, 0.0);  // the semi-implicit scheme's last forces are carried (the pair pushes)
  }
  ASSERT_EQ(d.walls.size(), c.walls.size());
  for (std::size_t k = 0; k < c.walls.size(); ++k) {
    EXPECT_EQ(d.walls[k].i, c.walls[k].i);
    EXPECT_EQ(d.walls[k].seg, c.walls[k].seg);
    EXPECT_EQ(d.walls[k].shear, c.walls[k].shear);
    EXPECT_EQ(d.walls[k].fn, c.walls[k].fn);
    EXPECT_EQ(d.walls[k].fs, c.walls[k].fs);
  }
  ASSERT_EQ(c.vx_step.size(), c.x.size());  // the semi-implicit scheme's velocities half a step on
  for (auto [a, b] : {std::pair{&c.vx_step, &d.vx_step}, {&c.vy_step, &d.vy_step}, {&c.omega_step, &d.omega_step}}) {
    expect_same_bits(*a, *b);
  }
  ASSERT_EQ(d.observers.size(), 2u);
  EXPECT_EQ(d.observers[0].name, "series");
  EXPECT_EQ(d.observers[0].bytes, std::string("row\0data\xff", 9));
  EXPECT_EQ(encode_checkpoint(d), bytes);  // and back to the same bytes
}

TEST(Checkpoint, ObserverFindsBlocksByName) {
  const Checkpoint c = real_checkpoint();
  ASSERT_NE(c.observer("series"), nullptr);
  EXPECT_EQ(*c.observer("series"), std::string("row\0data\xff", 9));
  ASSERT_NE(c.observer("wall_probe:gate"), nullptr);
  EXPECT_EQ(c.observer("wall_probe:gate")->size(), 40u);
  EXPECT_EQ(c.observer("wall_probe"), nullptr);  // whole names only
  EXPECT_EQ(c.observer(""), nullptr);
  EXPECT_EQ(Checkpoint{}.observer("series"), nullptr);
}

TEST(Checkpoint, StateComesBackWithMassesFromTheDensity) {
  const Checkpoint c = real_checkpoint();
  const ParticleState s = checkpoint_state(c, 2000.0);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.x, c.x);
  EXPECT_NEAR(s.mass[0], 2000.0 * M_PI * 0.01, 1e-9);
  EXPECT_NEAR(s.inv_mass[0], 1.0 / (2000.0 * M_PI * 0.01), 1e-15);
  EXPECT_NEAR(s.inv_inertia[0], 2.0 / (2000.0 * M_PI * 0.01 * 0.01), 1e-9);
  EXPECT_EQ(s.inv_mass[2], 0.0);  // fixed
  EXPECT_EQ(s.inv_inertia[2], 0.0);
  EXPECT_EQ(s.alive[3], 0);
}

TEST(Checkpoint, EveryTruncationIsRefusedNamingTheSource) {
  const std::string bytes = encode_checkpoint(real_checkpoint());
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    const std::string why = refusal(bytes.substr(0, cut), "run/cut.ckpt");
    ASSERT_TRUE(starts_with(why, "run/cut.ckpt: ")) << cut << ": " << why;
    // Cut inside the magic it is not a checkpoint at all; after it, it is a damaged one.
    if (cut < 28) {
      EXPECT_EQ(why, "run/cut.ckpt: not a debrisbox checkpoint") << cut;
    } else {
      EXPECT_NE(why.find("truncated or corrupt"), std::string::npos) << cut << ": " << why;
    }
  }
}

TEST(Checkpoint, CorruptCountsAreRefusedWithoutHugeAllocations) {
  const Checkpoint c = real_checkpoint();
  const std::string bytes = encode_checkpoint(c);
  const Layout l = layout(c);
  // The layout is the one the file has.
  ASSERT_EQ(get_u64(bytes, l.arrays[0]), c.x.size());
  ASSERT_EQ(get_u64(bytes, l.pairs), c.pairs.size());
  ASSERT_EQ(get_u64(bytes, l.walls), c.walls.size());
  ASSERT_EQ(get_u64(bytes, l.observers), 2u);
  std::vector<std::size_t> counts = {l.version, l.name, l.hash};
  counts.insert(counts.end(), std::begin(l.arrays), std::end(l.arrays));
  counts.insert(counts.end(), {l.pairs, l.walls, l.observers});
  counts.insert(counts.end(), l.observer_lengths.begin(), l.observer_lengths.end());
  for (const std::size_t at : counts) {
    const std::uint64_t was = get_u64(bytes, at);
    for (const std::uint64_t value : {std::numeric_limits<std::uint64_t>::max(), std::uint64_t{1} << 62,
                                      std::uint64_t{1} << 40, std::uint64_t{bytes.size()}, was + 1}) {
      std::string bad = bytes;
      put_u64(bad, at, value);
      const std::string why = refusal(bad);
      EXPECT_TRUE(starts_with(why, "run/x.ckpt: ")) << "count at byte " << at << " = " << value << ": " << why;
    }
  }
}

TEST(Checkpoint, ContactsNamingMissingIdsAreRefused) {
  const Checkpoint c = real_checkpoint();
  const std::string bytes = encode_checkpoint(c);
  const Layout l = layout(c);
  const std::size_t pair = l.pairs + 8, wall = l.walls + 8;
  // pair i, pair j, wall particle, wall segment, each out of its range on both sides.
  const std::vector<std::pair<std::size_t, std::vector<std::int64_t>>> fields = {
      {pair, {-1, 4, 1000000, std::numeric_limits<std::int32_t>::min()}},
      {pair + 4, {-1, 4, std::numeric_limits<std::int32_t>::max()}},
      {wall, {-1, 4, 77}},
      {wall + 4, {-1, 5, 6, 1 << 30}}};
  for (const auto& [at, values] : fields) {
    for (const std::int64_t v : values) {
      std::string bad = bytes;
      put_u32(bad, at, static_cast<std::uint32_t>(static_cast<std::int32_t>(v)));
      EXPECT_EQ(refusal(bad), "run/x.ckpt: contact names a missing id") << "byte " << at << " = " << v;
    }
  }
}

TEST(Checkpoint, InconsistentParticleArraysAreRefused) {
  Checkpoint c = real_checkpoint();
  c.omega.pop_back();
  EXPECT_EQ(refusal(encode_checkpoint(c)), "run/x.ckpt: inconsistent particle arrays");
  Checkpoint d = real_checkpoint();
  d.alive.push_back(1);
  EXPECT_EQ(refusal(encode_checkpoint(d)), "run/x.ckpt: inconsistent particle arrays");
}

TEST(Checkpoint, AnySingleFlippedByteIsRefusedOrReadsBackAsItself) {
  const std::string bytes = encode_checkpoint(real_checkpoint());
  int refused = 0;
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    try {
      const Checkpoint d = decode_checkpoint(bad, "run/x.ckpt");
      // Accepted (a changed double or name): it must then be exactly what the bytes say.
      ASSERT_EQ(encode_checkpoint(d), bad) << "byte " << at;
    } catch (const std::runtime_error& e) {
      ASSERT_TRUE(starts_with(e.what(), "run/x.ckpt: ")) << "byte " << at << ": " << e.what();
      ++refused;
    } catch (const std::exception& e) {
      FAIL() << "byte " << at << ": not a std::runtime_error: " << e.what();
    }
  }
  EXPECT_GT(refused, 100);  // every count, id and magic byte at least
}

TEST(Checkpoint, ForeignFilesAreNotCheckpoints) {
  std::string bytes = encode_checkpoint(real_checkpoint());
  std::string wrong = bytes;
  wrong[8 + 3] = 'X';  // "debXisbox-checkpoint"
  EXPECT_EQ(refusal(wrong), "run/x.ckpt: not a debrisbox checkpoint");
  EXPECT_EQ(refusal(""), "run/x.ckpt: not a debrisbox checkpoint");
  EXPECT_EQ(refusal("{\"particles\": []}\n"), "run/x.ckpt: not a debrisbox checkpoint");
  std::string long_magic = bytes;
  put_u64(long_magic, 0, 1ull << 50);  // a magic "length" pointing far past the end
  EXPECT_EQ(refusal(long_magic), "run/x.ckpt: not a debrisbox checkpoint");
}

TEST(Checkpoint, OtherFormatsAreRefusedSayingWhich) {
  std::string bytes = encode_checkpoint(real_checkpoint());
  std::string v1 = bytes;
  put_u32(v1, 28, 1);
  const std::string why1 = refusal(v1);
  EXPECT_TRUE(starts_with(why1, "run/x.ckpt: checkpoint format 1 (an older debrisbox's")) << why1;
  EXPECT_NE(why1.find("reads format 4 only"), std::string::npos) << why1;
  std::string v2 = bytes;  // 0.4.0's: its energy ledger has no rolling-resistance term
  put_u32(v2, 28, 2);
  EXPECT_TRUE(starts_with(refusal(v2), "run/x.ckpt: checkpoint format 2 (an older debrisbox's")) << refusal(v2);
  std::string v3 = bytes;  // 0.5.0's: no velocities at the step
  put_u32(v3, 28, 3);
  EXPECT_TRUE(starts_with(refusal(v3), "run/x.ckpt: checkpoint format 3 (an older debrisbox's")) << refusal(v3);
  std::string v5 = bytes;
  put_u32(v5, 28, 5);
  EXPECT_TRUE(starts_with(refusal(v5), "run/x.ckpt: checkpoint format 5 (a newer debrisbox's)")) << refusal(v5);
}

TEST(Checkpoint, TrailingBytesAreRefused) {
  const std::string bytes = encode_checkpoint(real_checkpoint());
  EXPECT_EQ(refusal(bytes + std::string(1, '\0')), "run/x.ckpt: trailing bytes after the checkpoint");
  EXPECT_EQ(refusal(bytes + bytes), "run/x.ckpt: trailing bytes after the checkpoint");
}

TEST(Checkpoint, FilesRoundTripAndAreNamedInErrors) {
  const test_support::TempDir tmp("debrisbox_checkpoint");
  const fs::path& dir = tmp.path();
  const Checkpoint c = real_checkpoint();
  write_checkpoint(dir / "checkpoints" / "t1.ckpt", c);
  EXPECT_EQ(encode_checkpoint(read_checkpoint(dir / "checkpoints" / "t1.ckpt")), encode_checkpoint(c));
  const std::string bytes = encode_checkpoint(c);
  write_file_atomically(dir / "cut.ckpt", bytes.substr(0, bytes.size() / 2));
  try {
    read_checkpoint(dir / "cut.ckpt");
    ADD_FAILURE() << "read a cut checkpoint";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(starts_with(e.what(), (dir / "cut.ckpt").string() + ": truncated or corrupt")) << e.what();
  }
}

}  // namespace
}  // namespace debrisbox
