// Checkpoints: the complete state of a run at one step, bit for bit, so that a resumed run
// reproduces the uninterrupted one exactly: the simulation's state and contact histories, and the state of
// every observer of the run (series, analyses, wall probes, frames, the run loop's own), each as an opaque
// named block that the observer encodes and decodes itself. Little-endian binary (io/binary_stream.h),
// atomic writes.
//
// Format 4 (debrisbox 0.6): str magic "debrisbox-checkpoint", u32 format, str program version, scene name,
// scene hash, f64 dt, time origin, u64 steps, removed, wall segments, the particle arrays, the velocities at the
// next step (empty under the lagged scheme), the pair and wall histories (i32 i, j or element, f64 shear, fn, fs), then u64 observer blocks, each str name
// and str bytes. Older formats lack state a resume needs (1 the observers, 2 the rolling-resistance ledger, 3 the
// velocities at the step), so they are refused.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/states/contact_history.h"

namespace debrisbox {

// One observer's state, encoded by the observer (its name is its key).
struct ObserverState {
  std::string name;
  std::string bytes;
};

struct Checkpoint {
  std::string program_version;
  std::string scene_name;
  std::string scene_hash;        // hex16 of the effective scene (chain included)
  double dt = 0.0;
  double time_origin = 0.0;      // s
  std::int64_t steps = 0;        // time = time_origin + steps * dt
  std::int64_t removed = 0;
  std::uint64_t segment_count = 0;
  // Particle state; masses are not stored: they follow from radius and the scene's density.
  std::vector<double> x, y, vx, vy, angle, omega, radius;
  std::vector<std::uint8_t> fixed, alive;
  // The velocities half a step on that the next step starts from (sim/simulation.h, "The velocity at the step"):
  // each empty (the lagged scheme), or one per particle.
  std::vector<double> vx_step, vy_step, omega_step;
  std::vector<PairHistory> pairs;
  std::vector<WallHistory> walls;
  std::vector<ObserverState> observers;

  double time() const { return time_origin + static_cast<double>(steps) * dt; }
  // The state saved under `name`, or null.
  const std::string* observer(std::string_view name) const;
};

std::string encode_checkpoint(const Checkpoint& c);
// Throws std::runtime_error naming the file when it is not a debrisbox checkpoint or is damaged.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& source);

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace debrisbox
