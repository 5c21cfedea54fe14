// Lesson measure "heap_angle" (src/observers/lessons/heap_angle.h) on a hand-made heap: disks whose tops, one
// column per bin, trace a left flank at 30 degrees and a right one at 20 degrees under a sharp apex give those
// two angles and their mean 25 degrees, fitted over the bins between 25 % and 75 % of the height only; disks
// below the surface, fixed disks and the base height do not change the angle; a flank of fewer than three such
// bins, or no mobile disk, gives no value; its parameters are refused at their path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "unit/observers/lesson_feed.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;
using test_support::place;

constexpr double kBin = 0.125;  // m, the bin width (binary: every disk falls in the bin meant for it)
constexpr double kR = 0.05;     // m
constexpr int kBins = 25, kApex = 10, kBuried = 3;
const double kLeft = std::tan(30.0 * M_PI / 180.0), kRight = std::tan(20.0 * M_PI / 180.0);
const double kHeight = kApex * kBin * kLeft;  // m, H: the apex bin's top above the base

// The top of bin b's surface disk above the base: the apex, then each flank falling by its slope per bin.
double top(int b) { return kHeight - (b < kApex ? (kApex - b) * kBin * kLeft : (b - kApex) * kBin * kRight); }

// kBins surface disks (ids 0-24), kBuried disks under the surface (25-27), and `fixed` (a fixed disk's entry,
// or nothing). Listed apart from each other; the feed places them.
std::string members(const std::string& fixed) {
  std::string list = fixed;
  for (int k = kBins + kBuried - 1; k >= 0; --k) {
    const std::string disk = R"({"position": [)" + std::to_string(0.25 * k) + R"(, 10], "radius": 0.05})";
    list = disk + (list.empty() ? "" : ", ") + list;
  }
  return R"("particles": {"list": [)" + list + R"(]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.3, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})";
}
// A fixed disk whose top is at y = 0: the default base.
const char* const kBedDisk = R"({"position": [-5, -0.05], "radius": 0.05, "fixed": true})";

// The heap over a base at `base`: disk b in bin b (centre x 0.0625 + 0.125 b), its top at top(b); the buried
// ones a disk diameter and more below the surface of bins 2, 10 and 20.
ParticleState heap(const Scene& scene, double base) {
  ParticleState s = initial_state(scene);
  for (int b = 0; b < kBins; ++b) {
    place(s, static_cast<std::size_t>(b), 0.0625 + kBin * b, base + top(b) - kR, 0.0, b == 4 ? -0.01 : 0.0);
  }
  const int buried[kBuried] = {2, 10, 20};
  for (int k = 0; k < kBuried; ++k) {
    place(s, static_cast<std::size_t>(kBins + k), 0.0625 + kBin * buried[k], base + top(buried[k]) - 3.0 * kR);
  }
  return s;
}

TEST(HeapAngle, EachFlanksAngleIsItsSurfacesSlopeAndTheValueTheirMean) {
  const Scene scene = test_support::load_lesson_scene(members(kBedDisk), "heap_angle", R"({"bin_width": 0.125})");
  LessonFeed feed(scene);
  feed.start(heap(scene, 0.0), 0.0);
  feed.row(heap(scene, 0.0), 0.05);
  const nlohmann::json m = feed.measured();
  EXPECT_NEAR(m.at("value").get<double>(), 25.0, 1e-9);
  EXPECT_NEAR(m.at("left").at("angle_deg").get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(m.at("right").at("angle_deg").get<double>(), 20.0, 1e-9);
  EXPECT_NEAR(m.at("left").at("slope").get<double>(), kLeft, 1e-12);
  EXPECT_NEAR(m.at("right").at("slope").get<double>(), -kRight, 1e-12);
  // Fitted: the left bins 3-7 (3 to 7 bins from the apex, between 0.25 H and 0.75 H), the right bins 14-21.
  EXPECT_EQ(m.at("left").at("bins"), 5);
  EXPECT_EQ(m.at("right").at("bins"), 8);
  EXPECT_DOUBLE_EQ(m.at("left").at("x_from_m").get<double>(), 0.125 + kBin * 3);  // bin centres
  EXPECT_DOUBLE_EQ(m.at("left").at("x_to_m").get<double>(), 0.125 + kBin * 7);
  EXPECT_DOUBLE_EQ(m.at("right").at("x_from_m").get<double>(), 0.125 + kBin * 14);
  EXPECT_DOUBLE_EQ(m.at("right").at("x_to_m").get<double>(), 0.125 + kBin * 21);
  EXPECT_NEAR(m.at("heap_height_m").get<double>(), kHeight, 1e-12);
  EXPECT_DOUBLE_EQ(m.at("apex_x_m").get<double>(), 0.125 + kBin * kApex);
  EXPECT_EQ(m.at("base_height_m"), 0.0) << "the top of the fixed disks";
  EXPECT_EQ(m.at("mobile_disks"), kBins + kBuried);
  EXPECT_DOUBLE_EQ(m.at("max_speed_m_per_s").get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(m.at("mu").get<double>(), 0.3);
  EXPECT_NEAR(m.at("atan_mu_deg").get<double>(), 16.69924423, 1e-8);
}

TEST(HeapAngle, AStatedBaseHeightLiftsTheHeapNotItsAngleAndAFixedDiskIsNoPartOfIt) {
  // A fixed disk high over the apex, where it would be the heap's top if it counted.
  const std::string high = R"({"position": [1.375, 9], "radius": 0.05, "fixed": true})";
  const Scene scene =
      test_support::load_lesson_scene(members(high), "heap_angle", R"({"bin_width": 0.125, "base_height": 2.5})");
  LessonFeed feed(scene);
  feed.start(heap(scene, 2.5), 0.0);
  const nlohmann::json m = feed.measured();
  EXPECT_NEAR(m.at("value").get<double>(), 25.0, 1e-9);
  EXPECT_NEAR(m.at("heap_height_m").get<double>(), kHeight, 1e-12);
  EXPECT_EQ(m.at("base_height_m"), 2.5);
}

TEST(HeapAngle, LessonCsvIsTheLatestProfileWithBothFits) {
  const Scene scene = test_support::load_lesson_scene(members(kBedDisk), "heap_angle", R"({"bin_width": 0.125})");
  const test_support::TempDir dir("heap_angle");
  LessonFeed feed(scene, dir.path());
  feed.start(heap(scene, 0.0), 0.0);
  feed.row(heap(scene, 0.0), 0.05);
  feed.measure().write_files(feed.simulation(), Observer::Stage::end);
  std::ifstream in(dir / "lesson.csv");
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "x_m,surface_height_m,left_fit_m,right_fit_m");
  int rows = 0;
  for (double x, h, left, right; std::getline(in, line); ++rows) {
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &x, &h, &left, &right), 4) << line;
    const int b = rows;
    EXPECT_DOUBLE_EQ(x, 0.125 + kBin * b) << "bin centres";
    EXPECT_NEAR(h, top(b), 1e-8) << "bin " << b << " (%.9g)";
    // The fitted lines over the bins fitted (they pass through the flanks' tops), NaN elsewhere.
    const bool on_left = b >= 3 && b <= 7, on_right = b >= 14 && b <= 21;
    EXPECT_TRUE(on_left ? std::abs(left - top(b)) < 1e-8 : std::isnan(left)) << "bin " << b << ": " << left;
    EXPECT_TRUE(on_right ? std::abs(right - top(b)) < 1e-8 : std::isnan(right)) << "bin " << b << ": " << right;
  }
  EXPECT_EQ(rows, kBins) << "one row per bin, the earlier profile replaced";
}

TEST(HeapAngle, AFlankOfFewerThanThreeBinsGivesNoValue) {
  const Scene scene = test_support::load_lesson_scene(members(kBedDisk), "heap_angle", R"({"bin_width": 0.125})");
  LessonFeed feed(scene);
  ParticleState s = heap(scene, 0.0);
  for (int b = kApex + 1; b < kBins; ++b) s.alive[static_cast<std::size_t>(b)] = 0;  // a cliff right of the apex
  s.alive[kBins + 2] = 0;
  feed.start(s, 0.0);
  const nlohmann::json m = feed.measured();
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_NE(m.at("why").get<std::string>().find("fewer than 3 bins"), std::string::npos);
  EXPECT_NEAR(m.at("left").at("angle_deg").get<double>(), 30.0, 1e-9);
  EXPECT_TRUE(m.at("right").at("angle_deg").is_null());
  EXPECT_EQ(m.at("right").at("bins"), 0);
}

TEST(HeapAngle, NoMobileDiskGivesNoHeap) {
  const Scene scene = test_support::load_lesson_scene(members(kBedDisk), "heap_angle", R"({"bin_width": 0.125})");
  LessonFeed feed(scene);
  ParticleState s = heap(scene, 0.0);
  for (int k = 0; k < kBins + kBuried; ++k) s.alive[static_cast<std::size_t>(k)] = 0;
  feed.start(s, 0.0);
  const nlohmann::json m = feed.measured();
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_TRUE(m.at("apex_x_m").is_null());
  EXPECT_EQ(m.at("heap_height_m"), 0.0);
  EXPECT_EQ(m.at("mobile_disks"), 0);
}

TEST(HeapAngle, RefusesBadParametersAtTheirPath) {
  const auto path = [](const std::string& fixed, const std::string& parameters) {
    return test_support::lesson_refusal(members(fixed), "heap_angle", parameters).json_path();
  };
  EXPECT_EQ(path(kBedDisk, ""), "/lesson/parameters/bin_width");
  EXPECT_EQ(path(kBedDisk, R"({"bin_width": 0})"), "/lesson/parameters/bin_width");
  EXPECT_EQ(path(kBedDisk, R"({"bin_width": -0.1})"), "/lesson/parameters/bin_width");
  EXPECT_EQ(path(kBedDisk, R"({"bin_width": 0.1, "base_height": "bed"})"), "/lesson/parameters/base_height");
  EXPECT_EQ(path(kBedDisk, R"({"bin_width": 0.1, "bins": 3})"), "/lesson/parameters/bins");
  const SceneError no_base = test_support::lesson_refusal(members(""), "heap_angle", R"({"bin_width": 0.1})");
  EXPECT_EQ(no_base.json_path(), "/lesson/parameters/base_height") << "no fixed disks to take the base from";
  EXPECT_NE(no_base.expected().find("no fixed disks"), std::string::npos) << no_base.what();
}

}  // namespace
}  // namespace debrisbox
