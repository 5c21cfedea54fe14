// When a run writes checkpoints:
//  - at the scene's /output/checkpoints times: checkpoints/t<T>.ckpt;
//  - every /output/checkpoint_every seconds of wall time (0: never): the rolling checkpoints/auto.ckpt,
//    replaced each time, so that a crash loses at most that much work;
//  - when SIGINT or SIGTERM arrives (app/run/interrupt.h): auto.ckpt, and then the run stops.
// `debrisbox SCENE --resume auto` continues from the newest of them (app/run/resume.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include "app/run/interrupt.h"
#include "scene/scene.h"

namespace debrisbox {

std::string checkpoint_file_name(double time);  // "t6.5.ckpt"

class CheckpointPolicy {
 public:
  // For a run at step `first_step` (counted from `time_origin`) to `end_steps`, writing into `dir`, with a
  // rolling checkpoint every `every` seconds of wall time (0: none).
  CheckpointPolicy(const Scene& scene, std::filesystem::path dir, double time_origin, std::int64_t first_step,
                   std::int64_t end_steps, double every);

  static std::filesystem::path rolling_file(const std::filesystem::path& dir) { return dir / "auto.ckpt"; }
  const std::filesystem::path& dir() const { return dir_; }

  // After step k: is anything due? Cheap enough for every step (the clock is read every 64 steps).
  bool due(std::int64_t k) const {
    return (next_ < scheduled_.size() && scheduled_[next_].first == k) || interrupt_signal() != 0 ||
           (every_ > std::chrono::steady_clock::duration::zero() && (k & 63) == 0 &&
            std::chrono::steady_clock::now() >= next_rolling_);
  }
  // What is due after step k (call when due(k)): the files to write; `interrupted` when a signal came.
  struct Due {
    std::vector<std::filesystem::path> files;
    int signal = 0;
  };
  Due take(std::int64_t k);

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<std::int64_t, std::filesystem::path>> scheduled_;  // step, file; ascending
  std::size_t next_ = 0;
  std::chrono::steady_clock::duration every_{};
  std::chrono::steady_clock::time_point next_rolling_;
};

}  // namespace debrisbox
