// What `debrisbox verify` reads from a run (src/app/verify/verify_quantities.h): the quantities a summary has, a velocity
// read at a time between output rows or just past the last one.
#include "app/verify/verify_quantities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace debrisbox {
namespace {

TEST(VerifyQuantities, ASummaryGivesTheQuantitiesItHas) {
  const nlohmann::json summary = nlohmann::json::parse(R"({
    "final": {"front": 865.3, "mean_speed": 25.4},
    "analysis": {"scattering": {"max_isolated": 373, "max_height_above_bed_m": 74.1},
                 "velocity_deviation_rms_mean_m_per_s": 4.07,
                 "segregation": {"final": {"slope_m_per_rank": 0.00055}, "initial": {"slope_m_per_rank": 0.00068}}},
    "walls": {"dam": {"impact_time": 7.03, "peak_normal_force_N_per_m": 1.36e7}}})");
  const CsvTable velocity = parse_csv_table(
      "# provenance\ntime_s,mean_speed_m_per_s,mean_flow_velocity_m_per_s\n1.9,8,7\n2.0,9,8.5\n5.95,20,18\n6.05,22,20\n",
      "mean_velocity.csv");
  const Quantities q = run_quantities(summary, &velocity);
  std::vector<std::string> names;
  for (const auto& [n, v] : q) names.push_back(n);
  EXPECT_EQ(names, (std::vector<std::string>{"mean_flow_velocity_2s_m_per_s", "mean_flow_velocity_6s_m_per_s", "front_m",
                                             "scattering_isolated", "scattering_height_m", "velocity_deviation_m_per_s",
                                             "dam_impact_time_s", "dam_peak_force_N_per_m", "boulder_slope_m_per_rank"}));
  EXPECT_EQ(quantity_value(q, "mean_flow_velocity_2s_m_per_s"), 8.5);
  EXPECT_DOUBLE_EQ(quantity_value(q, "mean_flow_velocity_6s_m_per_s"), 19.0) << "between the rows around 6 s";
  EXPECT_EQ(quantity_value(q, "dam_peak_force_N_per_m"), 1.36e7);
  EXPECT_TRUE(std::isnan(quantity_value(q, "deposit_length_m")));
  EXPECT_TRUE(std::isnan(value_at_time(velocity, "mean_speed_m_per_s", 10.0))) << "after the last row";
  EXPECT_EQ(value_at_time(velocity, "mean_speed_m_per_s", 6.09), 22.0) << "within half a row spacing of the end";
  EXPECT_TRUE(std::isnan(value_at_time(velocity, "mean_speed_m_per_s", 6.11)));
  EXPECT_TRUE(std::isnan(value_at_time(velocity, "mean_speed_m_per_s", 1.0))) << "before the first row";
  EXPECT_EQ(value_at_time(velocity, "mean_speed_m_per_s", 2.0000004), 9.0) << "the row within a microsecond";
}

TEST(VerifyQuantities, WithoutAnalysesTheSeriesMeanSpeedIsUsed) {
  const CsvTable series = parse_csv_table("time_s,mean_speed_m_per_s\n0,0\n2,4\n", "series.csv");
  const Quantities q = run_quantities(nlohmann::json::parse(R"({"final": {"front": 3}})"), &series);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0].first, "mean_speed_2s_m_per_s");
  EXPECT_EQ(q[0].second, 4.0);
}

}  // namespace
}  // namespace debrisbox
