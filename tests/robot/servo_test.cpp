// The servo layer: commands never move faster than Sony's recommended joint speeds, and the
// simulated joints follow them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "robot/robot.hpp"

namespace laylearn {
namespace {

TEST(ServoBank, CommandsMoveAtMostTheSpeedLimitPerFrame) {
  ServoBank s(zero_pose());
  s.set_target(JointId::LF_knee, 100);
  s.set_target(JointId::neck_pan, -80);
  s.set_target(JointId::LH_rotator, 500);  // clamped to the 115 deg limit
  EXPECT_EQ(s.targets()[JointId::LH_rotator], 115);
  const double knee_step = 5.3 * 180 / std::numbers::pi * 0.008;  // 2.43 deg per frame
  const double pan_step = 10.0 * 180 / std::numbers::pi * 0.008;  // 4.58 deg per frame
  s.step(0.008);
  EXPECT_NEAR(s.commands()[JointId::LF_knee], knee_step, 1e-12);
  EXPECT_NEAR(s.commands()[JointId::neck_pan], -pan_step, 1e-12);
  for (int i = 0; i < 100; ++i) s.step(0.008);
  EXPECT_EQ(s.commands()[JointId::LF_knee], 100);  // arrives exactly, no overshoot
  EXPECT_EQ(s.commands()[JointId::neck_pan], -80);
  EXPECT_THROW(s.set_target(JointId::mouth, std::nan("")), std::invalid_argument);
}

TEST(ServoBank, SpeedLimitsAreTheFactsFigures) {
  const double k = 180 / std::numbers::pi;
  EXPECT_NEAR(joint_info(JointId::RF_rotator).max_speed_deg_s, 4.9 * k, 1e-9);
  EXPECT_NEAR(joint_info(JointId::RH_elevator).max_speed_deg_s, 5.3 * k, 1e-9);
  EXPECT_NEAR(joint_info(JointId::LH_knee).max_speed_deg_s, 5.3 * k, 1e-9);
  EXPECT_NEAR(joint_info(JointId::neck_tilt).max_speed_deg_s, 3.2 * k, 1e-9);
  EXPECT_NEAR(joint_info(JointId::neck_pan).max_speed_deg_s, 10 * k, 1e-9);
  EXPECT_NEAR(joint_info(JointId::head_nod).max_speed_deg_s, 5.8 * k, 1e-9);
}

TEST(Servos, SimulatedJointsFollowWithinTheSpeedLimits) {
  static const auto model = RobotModel::load(flat_scene_path());
  Robot robot(model);
  robot.reset(0, 0, 0, default_stance());
  // Swing the head and lift a hind leg: a big step in several targets at once. (A front leg
  // raised this far would strike the lowered head: self-collision is simulated.)
  JointAngles t = default_stance();
  t[JointId::neck_pan] = 80;
  t[JointId::neck_tilt] = -60;
  t[JointId::head_nod] = 40;
  t[JointId::LH_rotator] = 60;
  t[JointId::LH_knee] = 90;
  robot.set_targets_deg(t);
  // A position servo lags its command and catches up a little faster (a loaded foot sticks,
  // then frees), so the speed is judged over 80 ms windows, and the lag is bounded.
  const std::array<JointId, 5> moved{JointId::neck_pan, JointId::neck_tilt, JointId::head_nod,
                                     JointId::LH_rotator, JointId::LH_knee};
  JointAngles window_start = robot.joint_positions_deg();
  for (int f = 1; f <= 125; ++f) {
    robot.step_frame();
    const JointAngles now = robot.joint_positions_deg();
    for (JointId j : moved)
      EXPECT_LT(std::abs(now[j] - robot.servos().commands()[j]), 12.0)
          << joint_name(j) << " lags at frame " << f;
    if (f % 10 == 0) {
      for (JointId j : moved) {
        const double speed = std::abs(now[j] - window_start[j]) / (10 * RobotModel::kFrameSeconds);
        EXPECT_LT(speed, 1.1 * joint_info(j).max_speed_deg_s) << joint_name(j) << " frame " << f;
      }
      window_start = now;
    }
  }
  // After 1 s every joint has arrived (within the servo's static error under load).
  const JointAngles end = robot.joint_positions_deg();
  for (JointId j : moved) EXPECT_NEAR(end[j], t[j], 3.0) << joint_name(j);
  EXPECT_FALSE(robot.fallen());
  EXPECT_EQ(robot.warnings(), 0);
}

}  // namespace
}  // namespace laylearn
