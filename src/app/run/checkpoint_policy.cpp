#include "app/run/checkpoint_policy.h"

#include <cmath>
#include <cstdio>

namespace debrisbox {

namespace fs = std::filesystem;

std::string checkpoint_file_name(double time) {
  char b[64];
  std::snprintf(b, sizeof b, "t%.6g.ckpt", time);
  return b;
}

CheckpointPolicy::CheckpointPolicy(const Scene& scene, fs::path dir, double time_origin, std::int64_t first_step,
                                   std::int64_t end_steps, double every)
    : dir_(std::move(dir)) {
  const double dt = scene.time.dt;
  for (double t : scene.output.checkpoints) {
    const std::int64_t k = std::llround((t - time_origin) / dt);
    if (k > first_step && k <= end_steps) scheduled_.emplace_back(k, dir_ / checkpoint_file_name(t));
  }
  every_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(every));
  next_rolling_ = std::chrono::steady_clock::now() + every_;
}

CheckpointPolicy::Due CheckpointPolicy::take(std::int64_t k) {
  Due due;
  while (next_ < scheduled_.size() && scheduled_[next_].first <= k) {
    if (scheduled_[next_].first == k) due.files.push_back(scheduled_[next_].second);
    ++next_;
  }
  due.signal = interrupt_signal();
  const auto now = std::chrono::steady_clock::now();
  const bool rolling = every_ > std::chrono::steady_clock::duration::zero() && (k & 63) == 0 && now >= next_rolling_;
  if (rolling || due.signal != 0) {
    due.files.push_back(rolling_file(dir_));
    next_rolling_ = now + every_;
  }
  return due;
}

}  // namespace debrisbox
