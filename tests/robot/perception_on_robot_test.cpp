// Perception on the real ERS-7 in the full field scene: the camera site sits clear of the head's
// own geoms, sees a ball ahead and not one behind the robot.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "robot/perception.hpp"
#include "robot/robot.hpp"

namespace laylearn {
namespace {

std::shared_ptr<const RobotModel> field_scene() {
  static const auto m = RobotModel::load(default_scene_path());
  return m;
}

Visibility visibility_of_ball_at(double bx, double by) {
  Robot robot(field_scene());
  robot.reset(-1000, 0, 0, default_stance(), bx, by);
  Rng rng(Seed(1));
  BallPerception p(robot.model(), find_camera_rig(robot.model()), robot.robot_model().ball_body(),
                   CameraSpec{}, PerceptionNoise{}, rng);
  return p.visibility(robot.data());
}

TEST(PerceptionOnRobot, SeesABallAheadAndNotOneBehind) {
  EXPECT_EQ(visibility_of_ball_at(-400, 0), Visibility::visible);
  EXPECT_EQ(visibility_of_ball_at(-300, 150), Visibility::visible);
  EXPECT_NE(visibility_of_ball_at(-1600, 0), Visibility::visible);
}

TEST(PerceptionOnRobot, TrueBallAngleAndDistanceAreMeasuredFromTheNeckBase) {
  Robot robot(field_scene());
  robot.reset(-1000, 0, 0, default_stance(), -400, 300);
  Rng rng(Seed(1));
  BallPerception p(robot.model(), find_camera_rig(robot.model()), robot.robot_model().ball_body(),
                   CameraSpec{}, PerceptionNoise{}, rng);
  const TorsoPose pose = robot.torso_pose();
  const double hx = pose.x_mm + 67.5 * std::cos(pose.heading_deg * M_PI / 180);
  const double hy = pose.y_mm + 67.5 * std::sin(pose.heading_deg * M_PI / 180);
  const auto truth = p.true_ball(robot.data());
  const auto ball = robot.ball();
  EXPECT_NEAR(truth.distance_mm, std::hypot(ball.x_mm - hx, ball.y_mm - hy), 2.0);
  EXPECT_NEAR(truth.angle_deg,
              std::atan2(ball.y_mm - hy, ball.x_mm - hx) * 180 / M_PI - pose.heading_deg, 0.5);
}

}  // namespace
}  // namespace laylearn
