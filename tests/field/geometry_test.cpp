// The field's geometry in millimetres (field/geometry.hpp) against hand-worked points; its
// agreement with models/field/field.xml is checked by ray casting in tests/robot/field_world_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "field/geometry.hpp"

namespace laylearn {
namespace {

TEST(FieldGeometry, DistanceToNearestWallMatchesHandWorkedPoints) {
  EXPECT_NEAR(distance_to_nearest_wall_mm(0, 0), 1450.0, 1e-9);  // the side walls
  EXPECT_NEAR(distance_to_nearest_wall_mm(2000, 0), std::hypot(200.0, 300.0), 1e-9);  // goal posts
  EXPECT_NEAR(distance_to_nearest_wall_mm(1900, 1200), 50.0 / std::sqrt(2.0), 1e-9);  // corner
  EXPECT_NEAR(distance_to_nearest_wall_mm(-1000, -1400), 50.0, 1e-9);
  EXPECT_NEAR(distance_to_nearest_wall_mm(2400, 0), 100.0, 1e-9);  // inside a goal: its back wall
}

TEST(FieldGeometry, InsideFieldExcludesCornersAndIncludesGoals) {
  EXPECT_TRUE(inside_field(0, 0));
  EXPECT_TRUE(inside_field(2190, 900));
  EXPECT_FALSE(inside_field(2190, 1440));  // in a corner triangle
  EXPECT_TRUE(inside_field(2450, 250));    // in the yellow goal
  EXPECT_FALSE(inside_field(2450, 350));   // in its side wall
  EXPECT_FALSE(inside_field(0, 1500));
}

TEST(FieldGeometry, TheWallSegmentsCloseTheFieldAndItsGoals) {
  // Four corner hypotenuses, four end-wall pieces, four goal side walls, two goal backs, two
  // side walls; every segment has length and lies on the field's outline.
  const auto& walls = field_wall_segments();
  ASSERT_EQ(walls.size(), 16u);
  double length = 0;
  for (const auto& w : walls) {
    const double l = std::hypot(w.b[0] - w.a[0], w.b[1] - w.a[1]);
    EXPECT_GT(l, 0.0);
    length += l;
  }
  // Side walls 2 x (4400 - 1000), corners 4 x 500 sqrt 2, end pieces 4 x (1450 - 500 - 300),
  // goal sides 4 x 300, goal backs 2 x 600.
  EXPECT_NEAR(length, 2 * 3400 + 4 * 500 * std::sqrt(2.0) + 4 * 650 + 4 * 300 + 2 * 600, 1e-9);
}

}  // namespace
}  // namespace laylearn
