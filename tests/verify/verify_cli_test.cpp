// `debrisbox verify --quick` as a user runs it: the scene part's files with their columns, the reference row's
// error 0, every error finite, and `check --verify DIR` printing the advice for the scene's family.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io/csv_table.h"
#include "scenes/cli_fixture.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

// A CSV of verify: its '#' lines, header and cells (double-quoted cells unquoted).
struct Table {
  std::vector<std::string> comments, header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << "no column " << name;
    return static_cast<std::size_t>(it - header.begin());
  }
};

Table read_table(const fs::path& file) {
  Table t;
  std::istringstream in(slurp(file));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) == 0) t.comments.push_back(line.substr(2));
    else if (t.header.empty()) t.header = split_csv_line(line);
    else t.rows.push_back(split_csv_line(line));
  }
  for (const auto& r : t.rows) EXPECT_EQ(r.size(), t.header.size()) << file;
  return t;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A cell that must hold a finite number.
void expect_finite(const std::string& cell, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  EXPECT_TRUE(!cell.empty() && *end == '\0' && std::isfinite(v)) << what << " = \"" << cell << "\"";
}

void expect_files(const fs::path& dir, const testing::CliResult& result) {
  for (const char* f : {"scenes.csv", "frontier.csv", "verify.json", "plots/frontier.png", "plots/frontier.gp",
                        "small_flow/seeds/sweep.csv", "small_flow/perturbations/sweep.csv", "small_flow/dt/sweep.csv",
                        "small_flow/kn_x0.3/sweep.csv"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_NE(result.out.find("scene small_flow"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("for the small_flow family"), std::string::npos) << result.out;
}

// Each quantity with both spreads and every variant's errors.
void expect_scenes_csv(const fs::path& dir) {
  const Table t = read_table(dir / "scenes.csv");
  ASSERT_FALSE(t.comments.empty());
  EXPECT_EQ(t.comments[0].rfind("debrisbox ", 0), 0u) << "the program version first";
  for (const char* c : {"scene", "quantity", "reference", "seed_mean", "seed_spread", "seed_runs", "perturbation_spread",
                        "perturbation_runs", "chaos_error", "dt_x0.5_value", "dt_x0.5_error_seed",
                        "dt_x0.5_error_perturbation", "dt_x2_value", "kn_x0.3_value", "kn_x0.3_error_seed"}) {
    t.column(c);
  }
  std::vector<std::string> quantities;
  for (const auto& r : t.rows) quantities.push_back(r[t.column("quantity")]);
  for (const char* q : {"mean_flow_velocity_2s_m_per_s", "front_m", "scattering_isolated", "scattering_height_m",
                        "velocity_deviation_m_per_s", "boulder_slope_m_per_rank"}) {
    EXPECT_NE(std::find(quantities.begin(), quantities.end(), q), quantities.end()) << q;
  }
  for (const auto& r : t.rows) {
    EXPECT_EQ(r[t.column("seed_runs")], "4");
    EXPECT_EQ(r[t.column("perturbation_runs")], "5") << "the reference and its 4 perturbed copies";
    expect_finite(r[t.column("seed_spread")], r[1] + " seed_spread");
    expect_finite(r[t.column("perturbation_spread")], r[1] + " perturbation_spread");
    for (std::size_t k = 0; k < t.header.size(); ++k) {
      if (ends_with(t.header[k], "_error_seed") || ends_with(t.header[k], "_error_perturbation")) {
        expect_finite(r[k], r[1] + " " + t.header[k]);
      }
    }
  }
}

// The reference at zero and every variant's numbers.
void expect_frontier_csv(const fs::path& dir) {
  const Table t = read_table(dir / "frontier.csv");
  for (const char* c : {"scene", "variant", "dt_s", "dt_factor", "kn_factor", "exit_status", "cpu_time_s", "speedup",
                        "largest_error_seed", "largest_error_seed_quantity", "largest_error_perturbation",
                        "chaos_excess", "chaos_bound", "energy_residual", "max_overlap_ratio", "within",
                        "strictly_within"}) {
    t.column(c);
  }
  std::vector<std::string> variants;
  for (const auto& r : t.rows) variants.push_back(r[t.column("variant")]);
  EXPECT_EQ(variants, (std::vector<std::string>{"reference", "dt_x0.5", "dt_x2", "kn_x0.3", "lagged", "perturbation_median"}));
  const auto& ref = t.rows.at(0);
  EXPECT_EQ(ref[t.column("largest_error_seed")], "0");
  EXPECT_EQ(ref[t.column("largest_error_perturbation")], "0");
  EXPECT_EQ(ref[t.column("speedup")], "1");
  EXPECT_EQ(ref[t.column("within")], "1");
  for (const auto& r : t.rows) {
    const std::string& v = r[t.column("variant")];
    expect_finite(r[t.column("largest_error_seed")], v + " largest_error_seed");
    expect_finite(r[t.column("largest_error_perturbation")], v + " largest_error_perturbation");
    expect_finite(r[t.column("cpu_time_s")], v + " cpu_time_s");
    expect_finite(r[t.column("max_overlap_ratio")], v + " max_overlap_ratio");
    if (v != "perturbation_median") {
      EXPECT_EQ(r[t.column("exit_status")], "0") << v;
    }
  }
  EXPECT_EQ(t.rows.at(2)[t.column("dt_factor")], "2");
  EXPECT_EQ(t.rows.at(3)[t.column("kn_factor")], "0.3");
}

void expect_verify_json(const fs::path& dir) {
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "verify.json"));
  EXPECT_EQ(j.at("mode"), "quick");
  ASSERT_EQ(j.at("families").size(), 1u);
  const nlohmann::json& f = j["families"][0];
  EXPECT_EQ(f.at("name"), "small_flow");
  EXPECT_EQ(f.at("seeds"), 4);
  const nlohmann::json& a = f.at("advice");
  for (const char* k : {"dt_factor", "dt_s", "kn_factor", "kn_dt_s", "strict_dt_factor", "strict_kn_factor"}) {
    EXPECT_TRUE(a.at(k).is_number()) << k;
  }
  EXPECT_GE(a["dt_factor"].get<double>(), 1.0);
  EXPECT_LE(a["kn_factor"].get<double>(), 1.0);
}

void expect_check_advice(const ScratchDir& dir) {
  const std::string scene = "'" + testing::source_path("scenes/verify/small_flow.json") + "'";
  const testing::CliResult r = run_cli(dir, "check " + scene + " --verify result");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("verify (debrisbox"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("for the small_flow family"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("criterion:"), std::string::npos) << r.out;
  // Without --verify, check looks in out/verify/ and says nothing when there is none.
  const testing::CliResult plain = run_cli(dir, "check " + scene);
  ASSERT_EQ(plain.status, 0);
  EXPECT_EQ(plain.out.find("verify (debrisbox"), std::string::npos) << plain.out;
  const testing::CliResult missing = run_cli(dir, "check " + scene + " --verify nowhere");
  EXPECT_NE(missing.out.find("no verify result in nowhere/verify.json"), std::string::npos) << missing.out;
}

// One run of the quick verify (a few seconds of runs), every file of it checked.
TEST(VerifyCli, QuickWritesTheTablesWithTheReferenceAtZeroAndCheckPrintsTheAdvice) {
  const ScratchDir dir("verify-quick");
  const testing::CliResult result = run_cli(dir, "verify --quick -o result --cache cache");
  ASSERT_EQ(result.status, 0) << result.out << result.err;
  const fs::path out = dir / "result";
  {
    SCOPED_TRACE("files");
    expect_files(out, result);
  }
  {
    SCOPED_TRACE("scenes.csv");
    expect_scenes_csv(out);
  }
  {
    SCOPED_TRACE("frontier.csv");
    expect_frontier_csv(out);
  }
  {
    SCOPED_TRACE("verify.json");
    expect_verify_json(out);
  }
  {
    SCOPED_TRACE("check");
    expect_check_advice(dir);
  }
}

TEST(VerifyCli, BadOptionsAreRefusedBeforeAnyRun) {
  const ScratchDir dir("verify-refused");
  const testing::CliResult one = run_cli(dir, "verify --quick --seeds 1 -o v");
  EXPECT_EQ(one.status, 2);
  EXPECT_NE(one.err.find("--seeds"), std::string::npos) << one.err;
  EXPECT_EQ(run_cli(dir, "verify --quick --jobs 0 -o v").status, 2);
  EXPECT_FALSE(fs::exists(dir / "v/scenes.csv"));
}

}  // namespace
}  // namespace debrisbox
