#include "app/bench/bench_lammps.h"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/bench/bench_scenes.h"
#include "app/bench/lammps_process.h"
#include "interop/lammps_export.h"
#include "io/atomic_file.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kFlowWarmupSteps = 8000;  // 2 s: the block has landed on the bed and flows
const fs::path kDeckRoot = "out/bench-lammps";

// One case, set up and exported: the scene, the state both programs start from, and the deck's folder.
struct PreparedCase {
  CaseTimes times;
  Scene scene;
  ParticleState start;
  fs::path deck;
  std::vector<std::string> approximations;  // the deck's, as export_lammps states them
};

// Binds this process (and so the LAMMPS it starts) to one CPU, the last it may run on, until destroyed.
class CpuBinding {
 public:
  CpuBinding() {
    if (sched_getaffinity(0, sizeof all_, &all_) != 0) return;
    int last = -1;
    for (int c = 0; c < CPU_SETSIZE; ++c) {
      if (CPU_ISSET(c, &all_)) last = c;
    }
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(last, &one);
    bound_ = last >= 0 && sched_setaffinity(0, sizeof one, &one) == 0;
  }
  ~CpuBinding() {
    if (bound_) sched_setaffinity(0, sizeof all_, &all_);
  }
  CpuBinding(const CpuBinding&) = delete;
  CpuBinding& operator=(const CpuBinding&) = delete;

 private:
  cpu_set_t all_{};
  bool bound_ = false;
};

void count_disks(PreparedCase& c) {
  for (std::size_t i = 0; i < c.start.size(); ++i) {
    if (c.start.mobile(i)) ++c.times.mobile;
    if (c.start.alive[i] && c.start.fixed[i]) ++c.times.fixed;
  }
}

PreparedCase prepare_flow(const VsLammpsCase& plan) {
  PreparedCase c;
  const double warmup = static_cast<double>(kFlowWarmupSteps) * kBenchDt;
  const double seconds = static_cast<double>(plan.steps) * kBenchDt;
  c.scene = load_scene_text(bed_flow_json(plan.disks, warmup + seconds, seconds), "bench_bed_flow.json");
  const auto sim = make_simulation(c.scene, initial_state(c.scene));
  for (std::int64_t k = 0; k < kFlowWarmupSteps; ++k) sim->step();
  c.start = sim->state();
  c.times.name = "flow";
  return c;
}

PreparedCase prepare_pile(const VsLammpsCase& plan) {
  PreparedCase c;
  const BenchSetup b = settle_box(plan.disks);
  const double seconds = static_cast<double>(plan.steps) * kBenchDt;
  c.scene = load_scene_text(pile_box_json(b, seconds), "bench_pile.json");
  c.start = b.settled;
  c.times.name = "pile";
  return c;
}

PreparedCase prepare(const VsLammpsCase& plan) {
  PreparedCase c = plan.name == "flow" ? prepare_flow(plan) : prepare_pile(plan);
  c.times.steps = plan.steps;
  count_disks(c);
  c.deck = kDeckRoot / (plan.name + "-" + std::to_string(plan.disks));
  const LammpsDeck deck = export_lammps(c.scene, c.start, c.deck);
  if (std::llround(deck.steps) != plan.steps) {
    throw std::runtime_error("the exported deck runs " + std::to_string(deck.steps) + " steps, not " +
                             std::to_string(plan.steps));
  }
  c.approximations = deck.approximations;
  return c;
}

// debrisbox's loop: the steps alone, from a simulation made (not timed) from the start state.
double time_debrisbox(const PreparedCase& c) {
  const auto sim = make_simulation(c.scene, c.start);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < c.times.steps; ++k) sim->step();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double time_lammps(const LammpsPrograms& programs, const PreparedCase& c, int ranks, std::string& version) {
  const LammpsRun run = run_lammps(programs, c.deck, ranks);
  if (run.loop.steps != c.times.steps) {
    throw std::runtime_error("LAMMPS ran " + std::to_string(run.loop.steps) + " steps of " + c.deck.string() +
                             ", not " + std::to_string(c.times.steps));
  }
  version = parse_lammps_version(run.log);
  return run.loop.seconds;
}

// The repetitions, interleaved: debrisbox and LAMMPS on one CPU, then LAMMPS on two ranks on every CPU.
CaseRow time_case(const LammpsPrograms& programs, PreparedCase& c, int repetitions, std::string& version) {
  for (int k = 0; k < repetitions; ++k) {
    {
      const CpuBinding one_cpu;
      c.times.debrisbox.push_back(time_debrisbox(c));
      c.times.lammps1.push_back(time_lammps(programs, c, 1, version));
    }
    c.times.lammps2.push_back(time_lammps(programs, c, 2, version));
  }
  return summarise(c.times);
}

void print_heading(int repetitions) {
  std::printf("debrisbox %s bench --vs-lammps: loop time of the same exported scene, median of %d interleaved runs\n"
              "(M particle-steps/s of the mobile disks; ratio = debrisbox / LAMMPS; debrisbox and LAMMPS 1 on one "
              "core, LAMMPS 2 MPI on two ranks; decks in %s/)\n%s",
              kVersion, repetitions, kDeckRoot.c_str(), vs_lammps_header().c_str());
  std::fflush(stdout);
}

void add_new(const std::vector<std::string>& sentences, std::vector<std::string>& to) {
  for (const std::string& a : sentences) {
    if (std::find(to.begin(), to.end(), a) == to.end()) to.push_back(a);
  }
}

}  // namespace

int bench_vs_lammps(const VsLammpsOptions& options) {
  if (const auto error = vs_lammps_option_error(options)) {
    std::fprintf(stderr, "error: %s\n", error->c_str());
    return 2;
  }
  LammpsPrograms programs;
  if (const auto missing = find_lammps_programs(programs)) {
    std::fprintf(stderr, "error: bench --vs-lammps: %s\n", missing->c_str());
    return 2;
  }
  print_heading(options.repetitions);
  std::vector<CaseRow> rows;
  std::string version = "unknown";
  std::vector<std::string> approximations;
  for (const VsLammpsCase& plan : plan_vs_lammps(options)) {
    PreparedCase c = prepare(plan);
    add_new(c.approximations, approximations);
    rows.push_back(time_case(programs, c, options.repetitions, version));
    std::printf("%s", vs_lammps_row(rows.back()).c_str());
    std::fflush(stdout);
  }
  std::printf("(LAMMPS %s)\n", version.c_str());
  for (const std::string& a : approximations) std::printf("LAMMPS's decks differ from the scenes thus: %s\n", a.c_str());
  if (!options.csv.empty()) write_file_atomically(options.csv, vs_lammps_csv(rows, kVersion, version));
  return 0;
}

}  // namespace debrisbox
