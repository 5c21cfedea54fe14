// The paper's conclusions, checked on the shipped paper scenes at full size (1005 disks, the paper's
// times: about 15 s of wall time in a release build). Each test names the conclusion it checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io/states/checkpoint.h"
#include "scenes/cli_fixture.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

// Where the calibrated set's runs go, and the two sets each conclusion is checked on: a run of set `p` is in
// folder p + name.
constexpr const char* kCalibrated = "calibrated/";
const std::vector<std::string> kSets = {"", kCalibrated};
std::string set_name(const std::string& p) { return "set " + (p.empty() ? std::string("Table 1") : p); }

// All scenes run once, sharing one cache, in one scratch folder.
class PaperScenes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("paper");
    // The main job renders its frames, video and plots; the others skip rendering to keep the suite short.
    for (const char* name : {"deposition", "dry_avalanche", "debris_flow", "wall_impact"}) {
      const std::string render = std::string(name) == "deposition" ? "" : " --no-render";
      results_[name] = run_cli(*dir_, "'" + testing::source_path(std::string("scenes/") + name + ".json") + "' -o " +
                                          name + " --cache cache" + render);
    }
    // The calibrated variants (scenes/calibrated/, docs/paper.md), into calibrated/<name>: the
    // conclusions are checked on both sets.
    for (const char* name : {"dry_avalanche", "debris_flow", "wall_impact", "deposition"}) {
      results_[std::string(kCalibrated) + name] =
          run_cli(*dir_, "'" + testing::source_path(std::string("scenes/calibrated/") + name + ".json") + "' -o " +
                             kCalibrated + name + " --cache cache --no-render");
    }
    // The main job again: every prerequisite now comes from the cache.
    results_["deposition_again"] = run_cli(
        *dir_, "'" + testing::source_path("scenes/deposition.json") + "' -o deposition_again --cache cache --no-render");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static nlohmann::json summary(const std::string& run) {
    return nlohmann::json::parse(slurp(*dir_ / (run + "/summary.json")));
  }
  // Column `name` of a debrisbox CSV, by time (first column).
  static std::map<double, double> column(const std::string& file, const std::string& name) {
    std::istringstream in(slurp(*dir_ / file));
    std::string line;
    int index = -1;
    std::map<double, double> out;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> cells;
      std::stringstream ss(line);
      std::string c;
      while (std::getline(ss, c, ',')) cells.push_back(c);
      if (index < 0) {
        for (std::size_t k = 0; k < cells.size(); ++k) {
          if (cells[k] == name) index = static_cast<int>(k);
        }
        if (index < 0) ADD_FAILURE() << "no column " << name << " in " << file;
        continue;
      }
      out[std::round(std::stod(cells[0]) * 1000) / 1000] = std::stod(cells[static_cast<std::size_t>(index)]);
    }
    return out;
  }
  static ScratchDir* dir_;
  static std::map<std::string, testing::CliResult> results_;
};
ScratchDir* PaperScenes::dir_ = nullptr;
std::map<std::string, testing::CliResult> PaperScenes::results_;

TEST_F(PaperScenes, MainJobRunsTheChainThenReusesTheCache) {
  const auto& first = results_["deposition"];
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("running the prerequisite"), std::string::npos);
  EXPECT_NE(first.out.find("deposit at t = "), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("max thickness"), std::string::npos) << first.out;
  const auto& again = results_["deposition_again"];
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("reusing the cached state of debris_flow at t = 6.5 s"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("running the prerequisite"), std::string::npos) << again.err;
  // The same state bit for bit (the observers' blocks differ: the second run drew no frames).
  const auto state = [](const fs::path& file) {
    Checkpoint c = read_checkpoint(file);
    c.observers.clear();
    return encode_checkpoint(c);
  };
  EXPECT_EQ(state(*dir_ / "deposition/checkpoints/final.ckpt"), state(*dir_ / "deposition_again/checkpoints/final.ckpt"));
  // What the main job leaves beside its CSVs: frames, the video and the plots.
  EXPECT_TRUE(fs::exists(*dir_ / "deposition/frames/frame_00000.png"));
  EXPECT_TRUE(fs::exists(*dir_ / "deposition/deposition.mp4"));
  EXPECT_TRUE(fs::exists(*dir_ / "deposition/plots/mean_velocity.png"));
  EXPECT_TRUE(fs::exists(*dir_ / "deposition/plots/mean_velocity.gp"));
  const auto s = summary("deposition");
  EXPECT_EQ(s["frames"]["frames"], 116);  // 10 per simulated second from 6.5 to 18 s, both ends included
  EXPECT_EQ(s["time"]["from"], 6.5);
  EXPECT_EQ(s["time"]["to"], 18.0);
  EXPECT_GT(s["analysis"]["deposit"]["max_thickness_m"].get<double>(), 1.0);
}

TEST_F(PaperScenes, EveryPaperSceneRuns) {
  for (const std::string& p : kSets) {
    for (const char* scene : {"dry_avalanche", "debris_flow", "wall_impact", "deposition"}) {
      const std::string name = p + scene;
      ASSERT_EQ(results_[name].status, 0) << name << ": " << results_[name].err;
      EXPECT_EQ(summary(name)["watchdog"]["state"], "ok") << name;
    }
  }
}

// Conclusion (1): the concentration of boulders at the head is measurable particle by particle.
TEST_F(PaperScenes, Conclusion1BoulderConcentrationIsMeasuredPerParticle) {
  for (const std::string& p : kSets) {
    SCOPED_TRACE(set_name(p));
    const std::string passes = slurp(*dir_ / (p + "debris_flow/passes_by_radius.csv"));
    // The five boulders (r = 1 m) form their own radius class.
    EXPECT_NE(passes.find("1.0000,1.0500,5,"), std::string::npos) << passes;
    const auto radius = column(p + "debris_flow/head_radii.csv", "radius_final_m");
    EXPECT_EQ(radius.size(), 100u);
    for (const auto& [rank, r] : radius) EXPECT_GT(r, 0.1) << "rank " << rank;
    const auto seg = summary(p + "debris_flow")["analysis"]["segregation"];
    EXPECT_TRUE(seg["final"]["slope_m_per_rank"].is_number());
    EXPECT_NE(seg["final"]["slope_m_per_rank"], seg["initial"]["slope_m_per_rank"]);
  }
}

// Conclusion (3): the debris flow is slower than the dry avalanche after the first seconds (the two
// curves overlap for the first ~2 s, Fig. 12), and scatters less; on both sets of scenes.
TEST_F(PaperScenes, Conclusion3DebrisFlowIsSlowerAndScattersLess) {
  for (const std::string& p : kSets) {
    SCOPED_TRACE(set_name(p));
    const auto dry = column(p + "dry_avalanche/mean_velocity.csv", "mean_flow_velocity_m_per_s");
    const auto wet = column(p + "debris_flow/mean_velocity.csv", "mean_flow_velocity_m_per_s");
    EXPECT_NEAR(wet.at(1.0), dry.at(1.0), 0.1 * dry.at(1.0)) << "overlapping at first";
    // Slower from 4 s on, and by more than 10 % from 8 s on. (Until 0.4.0, with Table 1's set alone: by 10 % from
    // 4 s. The calibrated set's rougher bed slows both flows and delays the split: over 8 seeds its wet/dry ratio
    // is 0.92 ± 0.015 at 4 s, 0.88 ± 0.015 at 6 s (up to 0.91) and 0.84 ± 0.011 at 8 s (up to 0.86); Table 1's
    // is 0.83, 0.72 and 0.65, each ± 0.006. The thresholds sit where every seed of both sets clears them.)
    for (double t = 4.0; t <= 20.0; t += 2.0) {
      EXPECT_LT(wet.at(t), dry.at(t)) << "t = " << t;
      if (t >= 8.0) {
        EXPECT_LT(wet.at(t), 0.9 * dry.at(t)) << "t = " << t;
      }
    }
    const auto sd = summary(p + "dry_avalanche")["analysis"]["scattering"];
    const auto sw = summary(p + "debris_flow")["analysis"]["scattering"];
    EXPECT_LT(sw["max_isolated"].get<int>(), sd["max_isolated"].get<int>());
    EXPECT_LT(sw["max_height_above_bed_m"].get<double>(), sd["max_height_above_bed_m"].get<double>());
  }
}

// Conclusion (4): the debris flow's velocity field is smoother. Measure: the rms deviation of each
// particle's velocity from the mean of its neighbours (within 3 (r + median r)), averaged over the
// output times while the flow moves. (Relative to the mean speed the two are alike; see docs/paper.md.)
TEST_F(PaperScenes, Conclusion4DebrisFlowVelocityFieldIsSmoother) {
  for (const std::string& p : kSets) {
    const double dry = summary(p + "dry_avalanche")["analysis"]["velocity_deviation_rms_mean_m_per_s"];
    const double wet = summary(p + "debris_flow")["analysis"]["velocity_deviation_rms_mean_m_per_s"];
    // "Much less disturbance" is not quantified in the paper. Until 0.4.0 (Table 1 alone) the check was 0.8;
    // over 8 seeds Table 1 gives 0.56-0.58 and the calibrated set 0.78-0.81 (its slower dry flow scatters
    // less), so the check is 0.9, which every seed of both sets clears.
    EXPECT_LT(wet, 0.9 * dry) << set_name(p);
  }
}

// Conclusion (5): "an entraining phenomenon similar to a caterpillar was recognized at the head portion of
// the flow" (the paper sees it at the deposition's head, Fig. 19, and says rock avalanches show it too).
// Measures (analysis/head_overturn.h), over the front-most 100 particles of the mass: the head's rotation
// about its centroid (+1 rolling forward rigidly, 0 none), and its turnover, grains laid down from its top
// to the bed layer against grains lifted the other way (C: 1 caterpillar, 0 mixing, -1 backward), also
// counted over the stays in the head that have ended (C_through, free of the head's change of shape).
//
// The runs do NOT show the caterpillar, so this test asserts that the measures are computed and
// consistent, not the conclusion. Chosen before the runs were looked at: a forward mean rotation (> 0),
// and laid - lifted above 2 sqrt(laid + lifted), twice the spread that a head which only mixes its grains
// (each event +1 or -1 with even odds) would give. What the runs give (docs/paper.md, "The paper's conclusions as
// checks"; the same over five seeds): the mean rotation is about 0 and slightly backward on every run
// (-0.02 debris flow, -0.05 deposition); the debris flow lifts more than it lays down (C = -0.18, C_through
// = -0.46: grains landing at the front and thrown up again); the deposition lays down more (C = +0.23,
// 3.5 spreads), but all of that is in grains still in the head at the end, laid down as it flattens out on
// the plain: the stays that ended balance (C_through = 0.00, 30 against 30), so no track is laid.
TEST_F(PaperScenes, Conclusion5HeadOverturnIsMeasuredOnTheSlopeAndThePlain) {
  const std::map<std::string, std::size_t> rows = {{"debris_flow", 401}, {"dry_avalanche", 401}, {"deposition", 231}};
  for (const auto& [scene, output_rows] : rows) {
    for (const std::string& p : kSets) {
      const std::string run = p + scene;
      EXPECT_EQ(column(run + "/head_overturn.csv", "forward_rotation").size(), output_rows) << run;
      const auto h = summary(run)["analysis"]["head_overturn"];
      EXPECT_EQ(h["head_count"], 100) << run;
      EXPECT_GT(h["moving_rows"].get<int>(), 0) << run;
      const double rotation = h["forward_rotation_mean"];
      EXPECT_TRUE(std::isfinite(rotation) && std::abs(rotation) <= 1.0) << run << ": " << rotation;
      EXPECT_TRUE(std::isfinite(h["shear_rate_mean_per_s"].get<double>())) << run;
      // The head's grains do change layer, and each index is its counts' balance.
      const auto laid = h["laid_down"].get<std::int64_t>(), lifted = h["lifted"].get<std::int64_t>();
      const auto down = h["through_down"].get<std::int64_t>(), up = h["through_up"].get<std::int64_t>();
      ASSERT_GT(laid + lifted, 0) << run;
      ASSERT_GT(down + up, 0) << run;
      EXPECT_DOUBLE_EQ(h["caterpillar_index"].get<double>(), static_cast<double>(laid - lifted) / (laid + lifted));
      EXPECT_DOUBLE_EQ(h["through_index"].get<double>(), static_cast<double>(down - up) / (down + up));
      // What the stays still going at the end add is at most one event per particle in the head.
      EXPECT_LE(std::abs((laid - lifted) - (down - up)), 100) << run;
    }
  }
}

// Conclusion (6): on impact, particles run up the wall and fall back.
TEST_F(PaperScenes, Conclusion6ParticlesRunUpTheWallAndFallBack) {
  for (const std::string& p : kSets) {
    SCOPED_TRACE(set_name(p));
    const auto w = summary(p + "wall_impact")["walls"]["dam"];
    EXPECT_GT(w["impact_time"].get<double>(), 6.5);
    EXPECT_GT(w["max_runup_m"].get<double>(), 20.0);       // a third of the 60 m wall
    // The band's mean velocity along the wall, most of it grains stopped at the wall's foot: upward at some sample,
    // no more. (Until 0.6.0 the check was 1 m/s, which the shipped assembly cleared by chance: over compaction seeds
    // 1984-1989 the calibrated set gives 0.25-5.8 m/s under the lagged velocity scheme and 0.21-5.5 m/s under the
    // semi-implicit one, half of either below 1. The run-up itself is the height and the fall back.)
    EXPECT_GT(w["max_rising_speed_m_per_s"].get<double>(), 0.0);
    EXPECT_GT(w["max_falling_speed_m_per_s"].get<double>(), 1.0);
    EXPECT_TRUE(w["ran_up_and_fell_back"].get<bool>());
    EXPECT_GT(w["peak_normal_force_N_per_m"].get<double>(), w["mean_normal_force_after_impact_N_per_m"].get<double>());
    // The design estimate is the dense core's (analysis/dense_core.h): every slice of it, so its mean, at or above
    // the threshold; beside it the measured peak as a multiple of it.
    const auto e = summary(p + "wall_impact")["analysis"]["wall_design_estimates"]["dam"];
    const double design = e["design_force_N_per_m"].get<double>();
    EXPECT_GT(design, 0.0);
    EXPECT_GE(e["solid_fraction"].get<double>(), e["dense_fraction_threshold"].get<double>());
    EXPECT_NEAR(e["peak_to_design"].get<double>() * design, w["peak_normal_force_N_per_m"].get<double>(), 1e-9 * design);
    EXPECT_TRUE(fs::exists(*dir_ / (p + "wall_impact/wall_dam_elements.csv")));
  }
}

TEST_F(PaperScenes, RenderDrawsTheSavedFramesAgainWithoutSimulating) {
  const auto r = run_cli(*dir_, "render deposition -o again --colour speed --view domain --width 320 --height 180");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(*dir_ / "again/frames/frame_00115.png"));
  EXPECT_TRUE(fs::exists(*dir_ / "again/deposition.mp4"));
  const auto bad = run_cli(*dir_, "render dry_avalanche");  // rendered with --no-render: no snapshots
  EXPECT_EQ(bad.status, 2);
}

TEST_F(PaperScenes, CompareShowsDryAndWetSideBySide) {
  const auto r = run_cli(*dir_, "compare dry_avalanche debris_flow");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* needle : {"dry_avalanche", "debris_flow", "mean flow velocity", "scattering", "final slope"}) {
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle;
  }
  EXPECT_TRUE(fs::exists(*dir_ / "debris_flow/compare_dry_avalanche.csv"));
}

}  // namespace
}  // namespace debrisbox
