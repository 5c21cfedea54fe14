#include "model/particle_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/scene_error.h"

namespace debrisbox {
namespace {

LogNormalGenerator small_generator() {
  LogNormalGenerator g;
  g.region_min = {0.0, 0.0};
  g.region_max = {10.0, 5.0};
  g.count = 500;
  g.median_radius = 0.1;
  g.sigma = 0.3;
  g.min_radius = 0.06;
  g.max_radius = 0.18;
  g.seed = 42;
  g.velocity = {0.5, -0.25};
  return g;
}

double distance_to_segment(Vec2d p, Vec2d a, Vec2d b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double along = ((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey);
  const double t = std::clamp(along, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ex), p.y - (a.y + t * ey));
}

// O(n^2) on purpose: independent of the grid the generator uses.
void expect_no_overlap(const std::vector<ParticleSpec>& a, const std::vector<ParticleSpec>& b,
                       bool same_set) {
  int overlaps = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = same_set ? i + 1 : 0; j < b.size(); ++j) {
      const double d = std::hypot(a[i].position.x - b[j].position.x,
                                  a[i].position.y - b[j].position.y);
      if (d < a[i].radius + b[j].radius - 1e-12) ++overlaps;
    }
  }
  EXPECT_EQ(overlaps, 0);
}

void expect_inside_region(const std::vector<ParticleSpec>& disks, const LogNormalGenerator& g) {
  for (const ParticleSpec& p : disks) {
    EXPECT_GE(p.position.x - p.radius, g.region_min.x - 1e-12);
    EXPECT_LE(p.position.x + p.radius, g.region_max.x + 1e-12);
    EXPECT_GE(p.position.y - p.radius, g.region_min.y - 1e-12);
    EXPECT_LE(p.position.y + p.radius, g.region_max.y + 1e-12);
  }
}

bool identical(const std::vector<ParticleSpec>& a, const std::vector<ParticleSpec>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].position.x != b[i].position.x || a[i].position.y != b[i].position.y ||
        a[i].radius != b[i].radius)
      return false;
  }
  return true;
}

TEST(ParticleGenerator, SameSeedGivesIdenticalDisks) {
  const auto g = small_generator();
  const auto first = generate_particles(g, {}, {}, "scene.json");
  const auto second = generate_particles(g, {}, {}, "scene.json");
  ASSERT_EQ(first.size(), 500u);
  EXPECT_TRUE(identical(first, second));
}

TEST(ParticleGenerator, DifferentSeedGivesDifferentDisks) {
  auto g = small_generator();
  const auto first = generate_particles(g, {}, {}, "scene.json");
  g.seed = 43;
  const auto second = generate_particles(g, {}, {}, "scene.json");
  EXPECT_FALSE(identical(first, second));
}

TEST(ParticleGenerator, GeneratedDisksDoNotOverlapAndStayInRegion) {
  const auto g = small_generator();
  const auto disks = generate_particles(g, {}, {}, "scene.json");
  ASSERT_EQ(disks.size(), 500u);
  expect_no_overlap(disks, disks, true);
  expect_inside_region(disks, g);
}

TEST(ParticleGenerator, AvoidsExistingDisks) {
  const auto g = small_generator();
  std::vector<ParticleSpec> existing(3);
  existing[0].position = {2.0, 2.0};
  existing[0].radius = 1.0;
  existing[1].position = {7.0, 3.0};
  existing[1].radius = 0.3;
  existing[2].position = {10.2, 1.0};  // mostly outside the region, reaching into it
  existing[2].radius = 0.5;
  const auto disks = generate_particles(g, existing, {}, "scene.json");
  ASSERT_EQ(disks.size(), 500u);
  expect_no_overlap(disks, disks, true);
  expect_no_overlap(disks, existing, false);
}

TEST(ParticleGenerator, AvoidsWallSegmentsIncludingClosingEdge) {
  const auto g = small_generator();
  Wall ramp;
  ramp.name = "ramp";
  ramp.points = {{-1.0, 0.5}, {4.0, 2.0}, {11.0, 4.0}};
  Wall triangle;
  triangle.name = "obstacle";
  triangle.points = {{6.0, 0.5}, {8.0, 0.5}, {7.0, 2.5}};
  triangle.closed = true;
  const auto disks = generate_particles(g, {}, {ramp, triangle}, "scene.json");
  ASSERT_EQ(disks.size(), 500u);

  int touching_walls = 0;
  for (const Wall& w : {ramp, triangle}) {
    std::vector<Vec2d> p = w.points;
    if (w.closed) p.push_back(p.front());
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      for (const ParticleSpec& d : disks) {
        if (distance_to_segment(d.position, p[i], p[i + 1]) < d.radius - 1e-12) ++touching_walls;
      }
    }
  }
  EXPECT_EQ(touching_walls, 0);
}

TEST(ParticleGenerator, RadiiStayWithinClipRange) {
  auto g = small_generator();
  g.sigma = 1.0;  // most draws fall outside [0.06, 0.18] and must be redrawn
  const auto disks = generate_particles(g, {}, {}, "scene.json");
  ASSERT_EQ(disks.size(), 500u);
  for (const ParticleSpec& d : disks) {
    EXPECT_GE(d.radius, g.min_radius);
    EXPECT_LE(d.radius, g.max_radius);
  }
}

TEST(ParticleGenerator, UnclippedRadiiFollowTheLogNormal) {
  LogNormalGenerator g;
  g.region_min = {0.0, 0.0};
  g.region_max = {10.0, 10.0};
  g.count = 20000;
  g.median_radius = 0.01;
  g.sigma = 0.4;
  g.min_radius = 1e-9;  // wide enough never to clip in practice
  g.max_radius = 1.0;
  g.seed = 7;
  const auto disks = generate_particles(g, {}, {}, "scene.json");
  ASSERT_EQ(disks.size(), 20000u);

  std::vector<double> log_r;
  for (const ParticleSpec& d : disks) log_r.push_back(std::log(d.radius));
  double mean = 0.0;
  for (double v : log_r) mean += v;
  mean /= static_cast<double>(log_r.size());
  double variance = 0.0;
  for (double v : log_r) variance += (v - mean) * (v - mean);
  const double std_dev = std::sqrt(variance / static_cast<double>(log_r.size() - 1));
  std::nth_element(log_r.begin(), log_r.begin() + 10000, log_r.end());
  const double median = std::exp(log_r[10000]);

  EXPECT_NEAR(median, g.median_radius, 0.02 * g.median_radius);
  EXPECT_NEAR(std_dev, g.sigma, 0.03 * g.sigma);
}

TEST(ParticleGenerator, PlacesBouldersWithTheirRadius) {
  auto g = small_generator();
  g.count = 200;
  g.boulder_count = 3;
  g.boulder_radius = 0.6;
  const auto disks = generate_particles(g, {}, {}, "scene.json");
  ASSERT_EQ(disks.size(), 203u);
  EXPECT_EQ(std::count_if(disks.begin(), disks.end(),
                          [](const ParticleSpec& d) { return d.radius == 0.6; }),
            3);
  expect_no_overlap(disks, disks, true);
  expect_inside_region(disks, g);
}

TEST(ParticleGenerator, OrdersBottomUpWithGeneratorVelocity) {
  const auto g = small_generator();
  const auto disks = generate_particles(g, {}, {}, "scene.json");
  EXPECT_TRUE(std::is_sorted(disks.begin(), disks.end(),
                             [](const ParticleSpec& a, const ParticleSpec& b) {
                               if (a.position.y != b.position.y) return a.position.y < b.position.y;
                               return a.position.x < b.position.x;
                             }));
  for (const ParticleSpec& d : disks) {
    EXPECT_EQ(d.velocity.x, 0.5);
    EXPECT_EQ(d.velocity.y, -0.25);
    EXPECT_EQ(d.angular_velocity, 0.0);
    EXPECT_FALSE(d.fixed);
  }
}

TEST(ParticleGenerator, NothingToGenerateGivesNoDisks) {
  auto g = small_generator();
  g.count = 0;
  EXPECT_TRUE(generate_particles(g, {}, {}, "scene.json").empty());
}

TEST(ParticleGenerator, OverfullRegionThrowsSceneError) {
  auto g = small_generator();
  g.region_max = {1.0, 1.0};
  g.count = 1000;  // about 31 m^2 of solid in 1 m^2
  try {
    generate_particles(g, {}, {}, "overfull.json");
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "overfull.json");
    EXPECT_EQ(e.json_path(), "/particles/generator");
    EXPECT_NE(e.expected().find("1000 disks"), std::string::npos) << e.what();
    EXPECT_NE(e.found().find("of 1000 placed in 1 x 1 m"), std::string::npos) << e.what();
  }
}

TEST(ParticleGenerator, BoulderLargerThanRegionThrows) {
  auto g = small_generator();
  g.boulder_count = 1;
  g.boulder_radius = 2.6;  // 5.2 m across, region is 5 m high
  try {
    generate_particles(g, {}, {}, "scene.json");
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.json_path(), "/particles/generator/boulder_radius");
  }
}

TEST(ParticleGenerator, DiskLargerThanRegionThrows) {
  auto g = small_generator();
  g.region_max = {10.0, 0.3};  // narrower than the largest disks
  try {
    generate_particles(g, {}, {}, "scene.json");
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.json_path(), "/particles/generator/max_radius");
  }
}

TEST(ParticleGenerator, PlacesOneHundredThousandDisks) {
  LogNormalGenerator g;
  g.region_min = {0.0, 0.0};
  g.region_max = {60.0, 60.0};  // packing about 0.26
  g.count = 100000;
  g.median_radius = 0.05;
  g.sigma = 0.3;
  g.min_radius = 0.02;
  g.max_radius = 0.15;
  g.seed = 2024;
  const auto start = std::chrono::steady_clock::now();
  const auto disks = generate_particles(g, {}, {}, "scene.json");
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  std::printf("[          ] 100000 disks generated in %.3f s\n", elapsed.count());
  EXPECT_EQ(disks.size(), 100000u);
}

}  // namespace
}  // namespace debrisbox
