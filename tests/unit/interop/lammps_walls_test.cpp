#include "interop/lammps_walls.h"

#include <gtest/gtest.h>

#include <cmath>

namespace debrisbox {
namespace {

ParticleState one_disk(double x, double y, double r) {
  ParticleState s;
  s.resize(1);
  s.x[0] = x;
  s.y[0] = y;
  s.radius[0] = r;
  return s;
}

Wall floor_wall(std::vector<Vec2d> points, Wall::Solid solid) {
  Wall w;
  w.name = "floor";
  w.points = std::move(points);
  w.solid_side = solid;
  return w;
}

TEST(LammpsWalls, AnEdgeAcrossTheBoxIsAnExactPlaneFacingTheDisks) {
  Scene scene;
  scene.walls.push_back(floor_wall({{-5, -1}, {5, -1}}, Wall::Solid::none));
  const LammpsWalls w = lammps_walls(scene, one_disk(0, 0, 0.5), Domain{{-5, -5}, {5, 5}});
  ASSERT_EQ(w.planes.size(), 1u);
  EXPECT_TRUE(w.disks.empty());
  EXPECT_TRUE(w.approximations.empty());
  EXPECT_DOUBLE_EQ(w.planes[0].normal.y, 1.0);
}

TEST(LammpsWalls, AShorterEdgeIsAStatedRowOfTouchingDisksBehindItsFace) {
  Scene scene;
  // Walking from x = 0 to x = 2 the right side (below) is solid: the disks go below, their tops on y = 0.
  scene.walls.push_back(floor_wall({{0, 0}, {2, 0}}, Wall::Solid::right));
  const LammpsWalls w = lammps_walls(scene, one_disk(1, 1, 0.2), Domain{{-5, -5}, {5, 5}});
  EXPECT_TRUE(w.planes.empty());
  ASSERT_EQ(w.approximations.size(), 1u);
  EXPECT_NE(w.approximations[0].find("wall \"floor\""), std::string::npos);
  ASSERT_EQ(w.disks.size(), 11u);  // 2 m in parts of at most 2 r_w = 0.2 m, both ends included
  for (const LammpsWallDisk& d : w.disks) {
    EXPECT_DOUBLE_EQ(d.radius, 0.1);
    EXPECT_DOUBLE_EQ(d.position.y, -0.1);
  }
  EXPECT_NEAR(w.disks[1].position.x - w.disks[0].position.x, 0.2, 1e-12);
}

}  // namespace
}  // namespace debrisbox
