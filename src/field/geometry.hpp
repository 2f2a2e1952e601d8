// The field's walls as seen from above, in millimetres: where a trial may place the robot and
// the ball, and how near a wall a point is. models/field/field.xml is the source of truth;
// FieldModel.WallsInTheModelAreWhereFieldGeometrySaysTheyAre (tests/robot/field_world_test.cpp)
// checks by ray casting that the two agree. Plain geometry: no robot, no MuJoCo.
#pragma once

#include <array>
#include <vector>

namespace laylearn {

namespace field {
inline constexpr double kHalfLengthMm = 2200.0;  // goal line at x = +-2200
inline constexpr double kHalfWidthMm = 1450.0;   // side walls' inner faces at y = +-1450
inline constexpr double kWallThicknessMm = 100.0;
inline constexpr double kWallHeightMm = 100.0;  // unverified (facts.md section 7)
inline constexpr double kCornerLegMm = 500.0;   // corner triangles' legs along each wall
inline constexpr double kGoalHalfWidthMm = 300.0;
inline constexpr double kGoalDepthMm = 300.0;
inline constexpr double kGoalHeightMm = 300.0;
}  // namespace field

// A wall face in the ground plane, from a to b (mm).
struct WallSegment {
  std::array<double, 2> a, b;
};

// The inner faces of every wall the ball or robot can touch from inside the field: side walls,
// end walls either side of the goal mouths, corner triangles and the goals' insides.
const std::vector<WallSegment>& field_wall_segments();

// Shortest ground-plane distance (mm) from a point to any wall face. For points inside the
// field (the goals included) this is the clearance to the nearest wall.
double distance_to_nearest_wall_mm(double x_mm, double y_mm);

// Whether a point lies on the playing side of the walls: inside the carpet rectangle minus the
// corner triangles, or inside a goal.
bool inside_field(double x_mm, double y_mm);

}  // namespace laylearn
