// Observers: everything that records a run (series, analyses, wall probes, frames, progress) is one, with
// one small interface. The run loop (app/run/run_loop.h) steps the simulation and calls them; they read the
// simulation and write files, never the other way round (scene -> simulation -> observers -> files).
//
// Each observer saves its whole state into every checkpoint and restores it from one, bit for bit, so that a
// run resumed from any checkpoint writes every file byte for byte as the uninterrupted run does. Adding an
// output means adding one observer: the loop, the checkpoints and resume need no change.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "io/binary_stream.h"
#include "sim/simulation.h"

namespace debrisbox {

class Observer {
 public:
  // When write_files is called: at a checkpoint (the files as they stand, so that a killed run keeps them
  // up to its last checkpoint) or at the end of the run (the final files).
  enum class Stage { checkpoint, end };

  virtual ~Observer() = default;

  // Unique within a run: the key of its state in a checkpoint.
  virtual std::string name() const = 0;
  // Once, at the start of a run that is not resumed, after its first output row (step 0).
  virtual void on_start(const Simulation&) {}
  // Whether on_step must be called after every step; most observers need only the output rows.
  virtual bool every_step() const { return false; }
  virtual void on_step(const Simulation&) {}
  // At every output time (once the watchdog has passed the state).
  virtual void on_row(const Simulation&) {}
  virtual void write_files(const Simulation&, Stage) {}
  // After the final write_files: the observer's part of summary.json. `process` is the block for what
  // describes this process rather than the results (timings), which a resumed run cannot reproduce.
  virtual void summarise(const Simulation&, nlohmann::json& /*summary*/, nlohmann::json& /*process*/) const {}

  // False for an observer that describes only this process (the progress line): nothing saved or restored.
  virtual bool has_state() const { return true; }
  virtual void save(BinaryWriter& out) const = 0;
  // Reads what save() wrote; throws std::runtime_error when it does not fit this observer.
  virtual void restore(BinaryReader& in) = 0;
};

// JSON state saved exactly (CBOR keeps every double's bits).
inline void save_json(BinaryWriter& out, const nlohmann::json& value) {
  const std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(value);
  out.str(std::string_view(reinterpret_cast<const char*>(cbor.data()), cbor.size()));
}
inline nlohmann::json restore_json(BinaryReader& in) {
  const std::string bytes = in.str();
  return nlohmann::json::from_cbor(bytes.begin(), bytes.end());
}

}  // namespace debrisbox
