// sweep.csv (src/app/sweep/sweep_table.h): the headline numbers taken from a summary.json, the cells quoted where
// they must be, a failed run's message, and rows for runs not run.
#include "app/sweep/sweep_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace debrisbox {
namespace {

const nlohmann::json kSummary = nlohmann::json::parse(R"({
  "final": {"mean_speed": 4.5, "front": 14.7},
  "analysis": {"deposit": {"length_m": 388.0, "settled": false, "formula": "text"}, "profiles": [1, 2]},
  "walls": {"dam": {"peak_normal_force_N_per_m": 1.3e7}},
  "energy": {"residual_ratio": 0.003},
  "time": {"to": 6.0, "dt": 2.5e-4},
  "particles": {"removed": 2, "count": 300},
  "process": {"wall_time_s": 1.0}, "settings": {"time": {"end": 6.0}}})");

TEST(SweepTable, HeadlinesAreTheResultsNumbersNamedByTheirPath) {
  const Headlines h = headline_numbers(kSummary);
  std::vector<std::string> names;
  for (const auto& [name, value] : h) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"final.front", "final.mean_speed", "energy.residual_ratio",
                                             "analysis.deposit.length_m", "analysis.deposit.settled",
                                             "walls.dam.peak_normal_force_N_per_m", "time.to", "particles.removed"}));
  SweepResult r;
  r.headlines = h;
  EXPECT_EQ(headline_value(r, "analysis.deposit.settled"), 0.0) << "a boolean as 0 or 1";
  EXPECT_EQ(headline_value(r, "walls.dam.peak_normal_force_N_per_m"), 1.3e7);
  EXPECT_TRUE(std::isnan(headline_value(r, "final.nothing")));
}

TEST(SweepTable, TheFirstErrorLineIsWhatARowSays) {
  EXPECT_EQ(first_error_line("waiting\nerror: box.json: /time/dt: expected x, found y\nmore\n"),
            "box.json: /time/dt: expected x, found y");
  EXPECT_EQ(first_error_line("\n  \nbox.json: the watchdog stopped the run at t = 1 s\nlast good state\n"),
            "box.json: the watchdog stopped the run at t = 1 s");
  EXPECT_EQ(first_error_line(""), "");
  EXPECT_EQ(first_error_line("error: " + std::string(400, 'x')).size(), 300u);
}

TEST(SweepTable, OneRowPerRunWithTheUnionOfTheHeadlines) {
  const std::vector<SweepParameter> params = parse_sweep_parameters({"/gravity=[0,-9.81],[0,-5]"});
  const std::vector<SweepRun> runs = sweep_runs(params, 1);
  std::vector<SweepResult> results(3);
  results[0].run = runs[0];
  results[0].seed = 7;
  results[0].status = 0;
  results[0].wall_s = 1.25;
  results[0].headlines = {{"final.mean_speed", 4.5}};
  results[1].run = runs[1];
  results[1].status = 2;
  results[1].message = "box.json: /time/dt: expected a, found b";
  results[2].run = runs[1];
  results[2].run.folder = "run-002";
  results[2].headlines = {{"final.front", 3.0}};
  results[2].status = 0;
  const std::string csv = sweep_csv({"debrisbox 0.2.0, sweep of scene box"}, params, results);
  EXPECT_EQ(csv,
            "# debrisbox 0.2.0, sweep of scene box\n"
            "run,/gravity,seed,exit_status,wall_time_s,particle_steps_per_s,final.mean_speed,final.front,message\n"
            "run-000,\"[0,-9.81]\",7,0,1.250,,4.5,,\n"
            "run-001,\"[0,-5]\",,2,,,,,\"box.json: /time/dt: expected a, found b\"\n"
            "run-002,\"[0,-5]\",,0,,,,3,\n");
  EXPECT_TRUE(results[0].done());
  EXPECT_FALSE(results[1].done());
  EXPECT_FALSE(SweepResult{}.done()) << "not run";
}

}  // namespace
}  // namespace debrisbox
