#include "app/verify/verify_runs.h"

#include <cstdlib>
#include <iostream>
#include <sstream>

#include "app/sweep/sweep_command.h"
#include "app/sweep/sweep_table.h"
#include "common/format.h"
#include "io/atomic_file.h"
#include "io/csv_table.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// One group: a sweep into dir/<scene>/<group> with `sets` (and `seeds` per point), then its rows.
struct Group {
  std::string folder;
  std::vector<std::string> sets;
  int seeds = 1;
};

std::vector<RunRecord> run_group(const SceneStudyPlan& plan, const StudySettings& st, const Group& g, int& signal) {
  const fs::path dir = st.dir / plan.name / g.folder;
  SweepOptions o;
  o.scene_file = plan.file;
  o.sets = g.sets;
  o.seeds = g.seeds;
  o.jobs = st.jobs;
  o.output_dir = dir.string();
  o.cache_dir = st.cache_dir;
  o.quiet = st.quiet;
  o.no_plots = true;  // the study draws its own figure
  const int status = sweep_command(o);
  if (status >= 128) signal = status - 128;
  std::vector<RunRecord> rows;
  std::error_code ec;
  if (fs::exists(dir / "sweep.csv", ec)) rows = read_sweep_rows(dir / "sweep.csv");
  for (RunRecord& r : rows) {
    const std::string run = r.folder;
    r.folder = (fs::path(plan.name) / g.folder / run).string();
    if (!r.done()) continue;
    try {
      r.measures = read_run_measures(dir / run);
    } catch (const std::exception& e) {
      r.message = std::string("exit status 0 but its outputs cannot be read: ") + e.what();
    }
  }
  return rows;
}

// `count` records: those of `rows`, the missing ones not run (a sweep refused before its first run).
std::vector<RunRecord> complete(std::vector<RunRecord> rows, std::size_t count, const std::string& folder) {
  for (std::size_t k = rows.size(); k < count; ++k) {
    RunRecord r;
    r.folder = folder;
    r.message = "not run";
    rows.push_back(r);
  }
  rows.resize(count);
  return rows;
}

std::string joined_values(const std::vector<std::string>& values) {
  std::string s;
  for (const std::string& v : values) s += (s.empty() ? "" : ",") + v;
  return s;
}

}  // namespace

std::string perturbation_values(double displacement, int count) {
  std::vector<std::string> values;
  for (int k = 1; k <= count; ++k) {
    values.push_back("{\"displacement\":" + exact_number(displacement) + ",\"seed\":" + std::to_string(k) + "}");
  }
  return joined_values(values);
}

std::vector<RunRecord> read_sweep_rows(const fs::path& sweep_csv) {
  std::vector<RunRecord> rows;
  for (const SweepRowRead& row : read_sweep_csv(sweep_csv).rows) {
    RunRecord r;
    r.folder = row.run;
    r.status = row.status;
    r.message = row.message;
    rows.push_back(std::move(r));
  }
  return rows;
}

SceneRuns run_scene_study(const SceneStudyPlan& plan, const StudySettings& st) {
  SceneRuns runs;
  const auto group = [&](const Group& g, std::size_t count) {
    const std::string folder = (fs::path(plan.name) / g.folder).string();
    if (runs.stop_signal) return complete({}, count, folder);
    return complete(run_group(plan, st, g, runs.stop_signal), count, folder);
  };
  const auto n = [](int count) { return static_cast<std::size_t>(count); };
  runs.seeds = group(Group{"seeds", {}, st.seeds}, n(st.seeds));
  const std::string nudges = "/particles/perturbation=" + perturbation_values(st.displacement, st.perturbations);
  runs.perturbations = group(Group{"perturbations", {nudges}, 1}, n(st.perturbations));
  std::vector<std::string> dts;
  // The Δt variants as one sweep; a Kn variant, or one under the other velocity scheme, as its own.
  const auto in_dt_sweep = [](const VariantSpec& v) { return v.kn_factor == 1.0 && !v.other_scheme; };
  for (const VariantSpec& v : plan.variants) {
    if (in_dt_sweep(v)) dts.push_back(exact_number(v.dt));
  }
  std::vector<RunRecord> dt_runs;
  if (!dts.empty()) dt_runs = group(Group{"dt", {"/time/dt=" + joined_values(dts)}, 1}, dts.size());
  std::size_t next_dt = 0;
  for (const VariantSpec& v : plan.variants) {
    if (in_dt_sweep(v)) runs.variants.push_back(dt_runs[next_dt++]);
    else runs.variants.push_back(group(Group{v.name, v.sets, 1}, 1).front());
  }
  return runs;
}

}  // namespace debrisbox
