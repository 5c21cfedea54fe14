// Radius classes and their legend labels (render/radius_classes.h).
#include <gtest/gtest.h>

#include "render/radius_classes.h"
#include "render_fixtures.h"

namespace debrisbox::render_test {
namespace {

TEST(RenderRadiusClasses, FollowThePaper) {
  RadiusClasses c;
  c.boulder_radius = 1.5;
  EXPECT_EQ(c.classify(0.3), 0);
  EXPECT_EQ(c.classify(0.5), 1);
  EXPECT_EQ(c.classify(0.74), 1);
  EXPECT_EQ(c.classify(0.75), 2);
  EXPECT_EQ(c.classify(1.2), 2);
  EXPECT_EQ(c.classify(1.5), 3);
  const auto labels = c.labels();
  ASSERT_EQ(labels.size(), 4u);
  EXPECT_EQ(labels[0], "r < 0.5 m");
  EXPECT_EQ(labels[1], "0.5 m \u2264 r < 0.75 m");
  EXPECT_EQ(labels[2], "r \u2265 0.75 m");
  EXPECT_EQ(labels[3], "boulder (r = 1.5 m)");
}

}  // namespace
}  // namespace debrisbox::render_test
