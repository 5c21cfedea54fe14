// The run loop of one scene, as a list of stages: step the simulation; tell the observers that watch every
// step; at the watchdog's cadence remove the particles that left the domain and let the watchdog look; at
// output rows tell every observer and check the scene's stop condition; write a checkpoint when one is due
// (checkpoint_policy.h). The loop's own state (the watchdog's memory, the departures so far, whether the stop
// condition was met) is saved with the observers', so a resumed run continues exactly.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/run/checkpoint_policy.h"
#include "io/states/checkpoint.h"
#include "observers/observer.h"
#include "scene/scene.h"
#include "sim/departures.h"
#include "sim/simulation.h"
#include "sim/watchdog.h"

namespace debrisbox {

struct RunResult {
  enum class End { end_time, stop_condition, watchdog, interrupted };
  End end = End::end_time;
  std::optional<WatchdogTrip> trip;
  int signal = 0;               // SIGINT or SIGTERM, when interrupted
  // This process only (a resumed run did part of the work): for the summary's `process` block.
  std::int64_t steps = 0;
  double particle_steps = 0.0;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;     // the run loop's thread: what the simulation cost, whatever else shares the cores
};

class RunLoop {
 public:
  // `end_steps`: the step (counted from the simulation's time origin) the run ends at. Checkpoints go to
  // `out_dir`/checkpoints, a rolling one every `checkpoint_every` seconds of wall time (0: none).
  RunLoop(Simulation& sim, const Scene& scene, std::string scene_hash, Domain domain, double critical_dt,
          std::int64_t end_steps, const std::filesystem::path& out_dir, double checkpoint_every);

  // Observers are called in the order they are added.
  void add(std::unique_ptr<Observer> observer);
  // Continues from a checkpoint of this scene: the loop's and every observer's state. SceneError naming
  // `source` when an observer's state is missing or does not fit.
  void restore(const Checkpoint& checkpoint, const std::string& source);

  // From the simulation's step to the end, the stop condition, a watchdog trip or SIGINT/SIGTERM (which
  // leave the rolling checkpoint). `fresh`: the run starts here (its first output row is step 0's).
  RunResult run(bool fresh);
  // The observers' final files and their parts of the summary (`process`: what describes this process).
  void finish(nlohmann::json& summary, nlohmann::json& process);

  // The complete state now: the simulation's and every observer's.
  Checkpoint capture() const;
  // Every observer's files as they stand, then the checkpoint: a crash loses at most what came after.
  void write_checkpoint(const std::filesystem::path& path);
  // The state at the last output row the watchdog passed (simulation only), for last_good.ckpt.
  const std::optional<Checkpoint>& last_good() const { return last_good_; }
  const CheckpointPolicy& checkpoints() const { return checkpoints_; }
  const Departures& departures() const { return departures_; }

 private:
  bool is_row(std::int64_t k) const { return k % out_every_ == 0 || k == end_steps_; }
  // Removal and the watchdog (at its cadence and every row); false when the watchdog tripped.
  bool check(RunResult& result);
  void remove_departed();  // the particles outside the domain, and the watchdog rebased when any left
  void record_row();
  bool stop_condition_met() const;
  void save_loop(BinaryWriter& out) const;
  void restore_loop(BinaryReader& in);

  Simulation& sim_;
  const Scene& scene_;
  std::string hash_;
  Domain domain_;
  Watchdog watchdog_;
  Departures departures_;
  std::int64_t end_steps_, out_every_;
  CheckpointPolicy checkpoints_;
  std::vector<std::unique_ptr<Observer>> observers_;
  std::vector<Observer*> step_observers_;  // those that watch every step
  std::int64_t alive_ = 0, fixed_ = 0;
  bool stopped_ = false;  // the stop condition was met
  std::optional<Checkpoint> last_good_;
};

}  // namespace debrisbox
