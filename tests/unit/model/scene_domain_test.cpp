// The domain of a run (src/model/scene_domain.h): the scene's own /domain, else the box of the walls and the
// root's disks (their radii included) widened on every side by half its larger side, at least 10 m.
#include "model/scene_domain.h"

#include <gtest/gtest.h>

#include <array>
#include <initializer_list>
#include <vector>

namespace debrisbox {
namespace {

ParticleState disks(std::initializer_list<std::array<double, 3>> xyr) {
  ParticleState s;
  s.resize(xyr.size());
  std::size_t i = 0;
  for (const auto& [x, y, r] : xyr) {
    s.x[i] = x;
    s.y[i] = y;
    s.radius[i++] = r;
  }
  return s;
}

Wall wall(std::vector<Vec2d> points) {
  Wall w;
  w.points = std::move(points);
  return w;
}

TEST(SceneDomain, TheScenesOwnDomainIsTakenAsItIs) {
  Scene scene;
  scene.domain = Domain{{-1, -2}, {3, 4}};
  const Domain d = scene_domain(scene, disks({{100, 100, 1}}));
  EXPECT_EQ(d.min.x, -1);
  EXPECT_EQ(d.min.y, -2);
  EXPECT_EQ(d.max.x, 3);
  EXPECT_EQ(d.max.y, 4);
}

TEST(SceneDomain, ASmallSceneIsWidenedByTenMetres) {
  Scene scene;
  scene.walls.push_back(wall({{0, 0}, {4, 0}}));
  const Domain d = scene_domain(scene, disks({{1, 2, 0.5}, {3, 1, 0.25}}));
  // The box: x from the wall's 0 to its 4, y from the wall's 0 to the first disk's top 2.5; margin 10.
  EXPECT_DOUBLE_EQ(d.min.x, -10.0);
  EXPECT_DOUBLE_EQ(d.max.x, 14.0);
  EXPECT_DOUBLE_EQ(d.min.y, -10.0);
  EXPECT_DOUBLE_EQ(d.max.y, 12.5);
}

TEST(SceneDomain, ALargeSceneIsWidenedByHalfItsLargerSide) {
  Scene scene;
  scene.walls.push_back(wall({{-50, 30}, {0, 0}, {150, -10}}));
  const Domain d = scene_domain(scene, disks({{20, 5, 1}}));
  // The box [-50, 150] x [-10, 30]: 200 m by 40 m, so 100 m on every side.
  EXPECT_DOUBLE_EQ(d.min.x, -150.0);
  EXPECT_DOUBLE_EQ(d.max.x, 250.0);
  EXPECT_DOUBLE_EQ(d.min.y, -110.0);
  EXPECT_DOUBLE_EQ(d.max.y, 130.0);
}

}  // namespace
}  // namespace debrisbox
