#include "app/bench/bench_lammps_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "io/table_writer.h"

namespace debrisbox {

namespace {

constexpr double kParticleStepsPerCase = 1e7;

}  // namespace

std::string vs_lammps_row(const CaseRow& r) {
  char line[256];
  const std::string label = r.name == "flow" ? "flow on a bed" : r.name;
  std::snprintf(line, sizeof line, "%-14s %8lld %6lld %7lld %12.2f %12.2f %7.2f %13.2f %7.2f\n", label.c_str(),
                static_cast<long long>(r.mobile), static_cast<long long>(r.fixed), static_cast<long long>(r.steps),
                r.debrisbox_rate / 1e6, r.lammps1_rate / 1e6, r.ratio1, r.lammps2_rate / 1e6, r.ratio2);
  return line;
}

std::optional<std::string> vs_lammps_option_error(const VsLammpsOptions& options) {
  if (options.cases.empty()) return "--case: expected flow and/or pile with --vs-lammps";
  for (const std::string& c : options.cases) {
    if (c != "flow" && c != "pile") {
      return "--case: with --vs-lammps expected flow or pile, found \"" + c + "\"";
    }
  }
  const bool piles = std::find(options.cases.begin(), options.cases.end(), "pile") != options.cases.end();
  if (piles && options.sizes.empty()) return "--sizes: at least one pile size";
  for (int n : options.sizes) {
    if (n < 10) return "--sizes: a pile of at least 10 disks, found " + std::to_string(n);
  }
  if (options.steps < 0) return "--steps: expected 0 (the default per case) or more, found " + std::to_string(options.steps);
  if (options.repetitions < 1) {
    return "--repetitions: expected at least 1 (3 by default), found " + std::to_string(options.repetitions);
  }
  return std::nullopt;
}

std::int64_t default_steps(int disks) {
  const auto steps = static_cast<std::int64_t>(kParticleStepsPerCase / std::max(disks, 1));
  return std::max<std::int64_t>(100, steps / 100 * 100);
}

std::vector<VsLammpsCase> plan_vs_lammps(const VsLammpsOptions& options) {
  const auto wants = [&](const char* c) {
    return std::find(options.cases.begin(), options.cases.end(), c) != options.cases.end();
  };
  const auto steps = [&](int disks) { return options.steps > 0 ? options.steps : default_steps(disks); };
  std::vector<VsLammpsCase> plan;
  if (wants("flow")) plan.push_back({"flow", 1000, steps(1000)});
  if (wants("pile")) {
    for (int n : options.sizes) plan.push_back({"pile", n, steps(n)});
  }
  return plan;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t h = values.size() / 2;
  return values.size() % 2 == 1 ? values[h] : 0.5 * (values[h - 1] + values[h]);
}

CaseRow summarise(const CaseTimes& t) {
  CaseRow r{t.name, t.mobile, t.fixed, t.steps};
  r.repetitions = static_cast<int>(std::min({t.debrisbox.size(), t.lammps1.size(), t.lammps2.size()}));
  const double particle_steps = static_cast<double>(t.mobile) * static_cast<double>(t.steps);
  r.debrisbox_rate = particle_steps / median(t.debrisbox);
  r.lammps1_rate = particle_steps / median(t.lammps1);
  r.lammps2_rate = particle_steps / median(t.lammps2);
  r.ratio1 = r.debrisbox_rate / r.lammps1_rate;
  r.ratio2 = r.debrisbox_rate / r.lammps2_rate;
  return r;
}

std::string vs_lammps_header() {
  char header[256];
  std::snprintf(header, sizeof header, "%-14s %8s %6s %7s %12s %12s %7s %13s %7s\n", "case", "N mobile", "fixed",
                "steps", "debrisbox", "LAMMPS 1", "ratio", "LAMMPS 2 MPI", "ratio");
  return header;
}

std::string vs_lammps_table(const std::vector<CaseRow>& rows) {
  std::string text = vs_lammps_header();
  for (const CaseRow& r : rows) text += vs_lammps_row(r);
  return text;
}

std::string vs_lammps_csv(const std::vector<CaseRow>& rows, const std::string& debrisbox_version,
                          const std::string& lammps_version) {
  TableText csv(TableWriter(
      {text_column("case"), integer_column("n_mobile"), integer_column("n_fixed"), integer_column("steps"),
       integer_column("repetitions"), number_column("debrisbox_particle_steps_per_s", "1/s", "%.6g"),
       number_column("lammps_1_rank_particle_steps_per_s", "1/s", "%.6g"), number_column("ratio_1_rank", "1", "%.4g"),
       number_column("lammps_2_ranks_particle_steps_per_s", "1/s", "%.6g"),
       number_column("ratio_2_ranks", "1", "%.4g")}));
  for (const CaseRow& r : rows) {
    csv.add({r.name, r.mobile, r.fixed, r.steps, r.repetitions, r.debrisbox_rate, r.lammps1_rate, r.ratio1,
             r.lammps2_rate, r.ratio2});
  }
  return csv_comments({"debrisbox " + debrisbox_version + " bench --vs-lammps against LAMMPS (" + lammps_version +
                       "): loop time of the same exported scene, medians; debrisbox and LAMMPS 1 on one core"}) +
         csv.text();
}

}  // namespace debrisbox
