// Checkpoints: the complete state of a run at one step, bit for bit, so that a resumed run
// reproduces the uninterrupted one exactly. Little-endian binary (io/binary_stream.h), atomic writes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "model/particle_state.h"
#include "sim/simulation.h"
#include "sim/watchdog.h"

namespace debrisbox {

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
  std::vector<PairHistory> pairs;
  std::vector<WallHistory> walls;
  WatchdogMemory watchdog;
  std::vector<std::string> series_lines;

  double time() const { return time_origin + static_cast<double>(steps) * dt; }
};

Checkpoint make_checkpoint(const Simulation& sim, const std::string& scene_name, const std::string& scene_hash,
                           const WatchdogMemory& watchdog, const std::vector<std::string>& series_lines);

// Particle state of a checkpoint, masses computed with `density`.
ParticleState checkpoint_state(const Checkpoint& c, double density);

std::string encode_checkpoint(const Checkpoint& c);
// Throws std::runtime_error naming the file when it is not a debrisbox checkpoint or is damaged.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& source);

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace debrisbox
