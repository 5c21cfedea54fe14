// What the lesson measures share (src/observers/lessons/lesson_geometry.h): a wall by name, and the particles'
// top surface in columns along x: the highest alive mobile disk's top above the base per column, a disk beyond
// either end in the end column, -1 for an empty one; removed, fixed and below-base disks not counted; the mean
// over the columns that hold a disk.
#include "observers/lessons/lesson_geometry.h"

#include <gtest/gtest.h>

#include <vector>

#include "scene/load_scene.h"

namespace debrisbox {
namespace {

// Disks of radius r at (x, y), mobile unless `fixed`.
ParticleState disks(const std::vector<std::vector<double>>& xyr, const std::vector<int>& fixed = {}) {
  ParticleState s;
  s.resize(xyr.size());
  for (std::size_t i = 0; i < xyr.size(); ++i) {
    s.x[i] = xyr[i][0];
    s.y[i] = xyr[i][1];
    s.radius[i] = xyr[i][2];
  }
  for (int i : fixed) s.fixed[static_cast<std::size_t>(i)] = 1;
  return s;
}

TEST(LessonGeometry, FindsAWallByItsName) {
  const Scene scene = load_scene_text(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "left", "points": [[-1, 0], [0, 0]]},
                           {"name": "right", "points": [[0, 0], [1, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})",
                                      "walls.json");
  ASSERT_NE(find_wall(scene, "right"), nullptr);
  EXPECT_EQ(find_wall(scene, "right"), &scene.walls[1]);
  EXPECT_EQ(find_wall(scene, "left"), &scene.walls[0]);
  EXPECT_EQ(find_wall(scene, "Right"), nullptr) << "names are matched exactly";
  EXPECT_EQ(find_wall(scene, ""), nullptr);
}

TEST(LessonGeometry, EachColumnsTopIsItsHighestDisksTopAboveTheBase) {
  // Four columns 0.5 m wide from x = 1 over a base at y = 0.25.
  const ParticleState s = disks({{1.25, 0.5, 0.125},    // column 0: top 0.625 - 0.25
                                 {1.30, 1.0, 0.125},    // column 0, higher: 1.125 - 0.25
                                 {2.25, 0.375, 0.25},   // column 2: 0.625 - 0.25
                                 {-3.0, 0.5, 0.125},    // left of the columns: in column 0, lower
                                 {9.0, 2.0, 0.125}});   // right of them: in column 3
  const std::vector<double> tops = column_tops(s, 1.0, 0.5, 4, 0.25);
  ASSERT_EQ(tops.size(), 4u);
  EXPECT_DOUBLE_EQ(tops[0], 0.875);
  EXPECT_EQ(tops[1], -1.0) << "an empty column";
  EXPECT_DOUBLE_EQ(tops[2], 0.375);
  EXPECT_DOUBLE_EQ(tops[3], 1.875);
  EXPECT_DOUBLE_EQ(mean_top(tops), (0.875 + 0.375 + 1.875) / 3.0) << "the empty column is left out";
}

TEST(LessonGeometry, RemovedFixedAndBelowBaseDisksAreNotTheSurface) {
  ParticleState s = disks({{0.25, 0.5, 0.125}, {0.25, 3.0, 0.125}, {0.25, 4.0, 0.125}, {0.75, -0.1, 0.125}}, {2});
  s.alive[1] = 0;
  const std::vector<double> tops = column_tops(s, 0.0, 0.5, 2, 0.0);
  EXPECT_DOUBLE_EQ(tops[0], 0.625) << "disk 1 left the domain, disk 2 is fixed";
  EXPECT_EQ(tops[1], -1.0) << "disk 3's centre is below the base, though its top is above it";
}

TEST(LessonGeometry, TheMeanOfNoColumnIsZero) {
  EXPECT_EQ(mean_top({-1.0, -1.0}), 0.0);
  EXPECT_EQ(mean_top({}), 0.0);
  EXPECT_EQ(column_tops(ParticleState{}, 0.0, 1.0, 3, 0.0), std::vector<double>(3, -1.0));
}

}  // namespace
}  // namespace debrisbox
