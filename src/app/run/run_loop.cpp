#include "app/run/run_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "common/scene_error.h"
#include "sim/checkpoint_state.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {
constexpr const char* kLoopState = "run";
constexpr const char* kLedgerState = "energy";  // the simulation's energy ledger
}  // namespace

RunLoop::RunLoop(Simulation& sim, const Scene& scene, std::string scene_hash, Domain domain, double critical_dt,
                 std::int64_t end_steps, const fs::path& out_dir, double checkpoint_every)
    : sim_(sim),
      scene_(scene),
      hash_(std::move(scene_hash)),
      domain_(domain),
      watchdog_(scene.watchdog, critical_dt),
      departures_(sim, domain),
      end_steps_(end_steps),
      out_every_(std::max<std::int64_t>(1, std::llround(scene.time.output_interval / scene.time.dt))),
      checkpoints_(scene, out_dir / "checkpoints", sim.time_origin(), sim.steps(), end_steps, checkpoint_every) {
  sim_.watch_overlaps(scene.watchdog.max_overlap_ratio);
  alive_ = sim_.alive_count();
  fixed_ = std::count(sim_.state().fixed.begin(), sim_.state().fixed.end(), std::uint8_t{1});
}

void RunLoop::add(std::unique_ptr<Observer> observer) {
  if (observer->every_step()) step_observers_.push_back(observer.get());
  observers_.push_back(std::move(observer));
}

void RunLoop::restore(const Checkpoint& c, const std::string& source) {
  const auto restore_one = [&](const std::string& name, auto&& read) {
    const std::string* bytes = c.observer(name);
    if (!bytes) {
      throw SceneError(source, "--resume", "a checkpoint holding the state of \"" + name + "\"",
                       "none (the run that wrote it had no " + name + (name == "frames" ? ": resume with --no-render)" : ")"));
    }
    try {
      BinaryReader in(*bytes, source + " (" + name + ")");
      read(in);
      if (!in.at_end()) throw std::runtime_error("trailing bytes");
    } catch (const std::exception& e) {
      throw SceneError(source, "--resume", "the state of \"" + name + "\" as this program writes it", e.what());
    }
  };
  restore_one(kLoopState, [&](BinaryReader& in) { restore_loop(in); });
  restore_one(kLedgerState, [&](BinaryReader& in) {
    EnergyLedger ledger;
    ledger.restore(in);
    sim_.restore_ledger(ledger);
  });
  for (const auto& o : observers_) {
    if (o->has_state()) restore_one(o->name(), [&](BinaryReader& in) { o->restore(in); });
  }
}

void RunLoop::save_loop(BinaryWriter& out) const {
  const WatchdogMemory& m = watchdog_.memory();
  out.u8(m.started ? 1 : 0);
  out.f64(m.energy_min);
  out.f64(m.kinetic_peak);
  out.f64(m.elastic_peak);
  out.u8(stopped_ ? 1 : 0);
  departures_.save(out);
}

void RunLoop::restore_loop(BinaryReader& in) {
  WatchdogMemory m;
  m.started = in.u8() != 0;
  m.energy_min = in.f64();
  m.kinetic_peak = in.f64();
  m.elastic_peak = in.f64();
  watchdog_.restore(m);
  stopped_ = in.u8() != 0;
  departures_.restore(in);
}

Checkpoint RunLoop::capture() const {
  Checkpoint c = make_checkpoint(sim_, scene_.name, hash_);
  BinaryWriter loop;
  save_loop(loop);
  c.observers.push_back({kLoopState, loop.bytes()});
  BinaryWriter ledger;
  sim_.ledger().save(ledger);
  c.observers.push_back({kLedgerState, ledger.bytes()});
  for (const auto& o : observers_) {
    if (!o->has_state()) continue;
    BinaryWriter w;
    o->save(w);
    c.observers.push_back({o->name(), w.bytes()});
  }
  return c;
}

void RunLoop::write_checkpoint(const fs::path& path) {
  for (const auto& o : observers_) o->write_files(sim_, Observer::Stage::checkpoint);
  debrisbox::write_checkpoint(path, capture());
}

// First what the step saw (a wall crossed, an overlap past the limit: the watchdog reports it), then a
// departure that no energy explains, then the watchdog's look at the state.
bool RunLoop::check(RunResult& result) {
  if (!sim_.event()) {
    result.trip = departures_.record(sim_);
    if (!result.trip) remove_departed();
  }
  if (!result.trip) result.trip = watchdog_.check(sim_);
  if (!result.trip) return true;
  result.end = RunResult::End::watchdog;
  return false;
}

void RunLoop::remove_departed() {
  const std::int64_t gone = sim_.remove_outside(domain_.min, domain_.max);
  if (gone > 0) {
    alive_ -= gone;
    watchdog_.rebase();  // their energy left with them
  }
}

void RunLoop::record_row() {
  for (const auto& o : observers_) o->on_row(sim_);
  last_good_ = make_checkpoint(sim_, scene_.name, hash_);
  stopped_ = stop_condition_met();
}

// The scene's /stop: the mean kinetic energy per mobile particle below its threshold (from `after` on).
bool RunLoop::stop_condition_met() const {
  if (!scene_.stop || sim_.time() < scene_.stop->after - 0.5 * scene_.time.dt) return false;
  const double mobile = static_cast<double>(std::max<std::int64_t>(1, alive_ - fixed_));
  return sim_.measure_energy().kinetic / mobile < scene_.stop->kinetic_energy_per_particle;
}

namespace {
// CPU seconds this thread has used (the frame worker's are its own).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

RunResult RunLoop::run(bool fresh) {
  RunResult result;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  const std::int64_t first_step = sim_.steps();
  if (fresh) {
    sim_.begin_ledger();
    if (!check(result)) return result;
    record_row();
    for (const auto& o : observers_) o->on_start(sim_);
  }
  while (!stopped_ && sim_.steps() < end_steps_) {
    sim_.step();
    for (Observer* o : step_observers_) o->on_step(sim_);
    result.particle_steps += static_cast<double>(alive_);
    const std::int64_t k = sim_.steps();
    const bool row = is_row(k);
    if ((row || watchdog_.due(k) || sim_.event()) && !check(result)) break;
    if (row) record_row();
    if (checkpoints_.due(k)) {
      const CheckpointPolicy::Due due = checkpoints_.take(k);
      for (const fs::path& file : due.files) write_checkpoint(file);
      if (due.signal != 0) {
        result.end = RunResult::End::interrupted;
        result.signal = due.signal;
        break;
      }
    }
  }
  if (result.end == RunResult::End::end_time && stopped_) result.end = RunResult::End::stop_condition;
  result.steps = sim_.steps() - first_step;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cpu_seconds = thread_cpu_seconds() - cpu_start;
  return result;
}

void RunLoop::finish(nlohmann::json& summary, nlohmann::json& process) {
  for (const auto& o : observers_) o->write_files(sim_, Observer::Stage::end);
  for (const auto& o : observers_) o->summarise(sim_, summary, process);
}

}  // namespace debrisbox
