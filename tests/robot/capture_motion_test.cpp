// Capture physics on the ERS-7 in the field scene (issue 5): the capture motion traps a ball in
// front of the chest and the head-tilt sensor reports it; with no ball, or with the ball 250 mm
// away, it reports none; a robot that walks into the ball without lowering its head pushes it
// away; the kick sends a captured ball to the side asked for; the turn turns half a turn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"
#include "robot/capture_motion.hpp"
#include "robot/gait_file.hpp"
#include "robot/kick_motion.hpp"
#include "robot/mujoco_fk.hpp"
#include "robot/robot.hpp"
#include "robot/turn_motion.hpp"
#include "robot/walk_engine.hpp"

namespace laylearn {
namespace {

std::shared_ptr<const RobotModel> field() {
  static const auto m = RobotModel::load(default_scene_path());
  return m;
}
const GaitParams& gait() {
  static const GaitParams g = read_gait_file(initial_gait_path());
  return g;
}

Vec3mm ball_in_body(const Robot& r) {
  const mjData* d = r.data();
  return world_to_body_mm(d, r.robot_model().torso_body(),
                          d->xpos + 3 * r.robot_model().ball_body());
}

// The ball's world position `ahead_mm` in front of the neck base (body x = 67.5) and `left_mm`
// to the side of a robot standing at (x, y, heading).
std::pair<double, double> ahead_of(double x, double y, double heading_deg, double ahead_mm,
                                   double left_mm) {
  const double h = heading_deg * M_PI / 180, bx = 67.5 + ahead_mm;
  return {x + bx * std::cos(h) - left_mm * std::sin(h),
          y + bx * std::sin(h) + left_mm * std::cos(h)};
}

struct Capture {
  bool captured;
  double tilt_deg;
  Vec3mm ball_start, ball_end;
  BallTouch touch;  // when the tilt was read
};

Capture standing_capture(double x, double y, double heading, double ahead_mm, double left_mm,
                         double start_tilt_deg = 0, CaptureSettings settings = {},
                         const GaitParams& g = gait()) {
  Robot robot(field());
  JointAngles stance = WalkEngine(g).stance(default_stance());
  stance[JointId::neck_tilt] = start_tilt_deg;
  const auto [bx, by] = ahead_of(x, y, heading, ahead_mm, left_mm);
  robot.reset(x, y, heading, stance, bx, by);
  const Vec3mm start = ball_in_body(robot);
  CaptureMotion m(g, settings);
  m.start(robot);
  while (!m.step(robot)) robot.step_frame();
  const BallTouch touch = robot.ball_touch();
  return {m.captured(), m.sensed_tilt_deg(), start, ball_in_body(robot), touch};
}

TEST(CaptureMotion, ABallInFrontOfTheChestIsTrappedAndSensed) {
  // Touching the chest (75 mm ahead of the neck base: the chest's face is at 100 - 67.5 + 42)
  // and 15 mm clear of it, straight ahead and 20 mm to the side, in three poses on the field.
  for (const auto& [x, y, h] :
       {std::tuple{0.0, 0.0, 0.0}, {-900.0, 400.0, 135.0}, {700.0, -500.0, -60.0}}) {
    for (double ahead : {75.0, 90.0}) {
      for (double left : {0.0, 20.0}) {
        const Capture c = standing_capture(x, y, h, ahead, left);
        EXPECT_TRUE(c.captured) << "ahead " << ahead << " left " << left << " tilt " << c.tilt_deg;
        EXPECT_GT(c.tilt_deg, CaptureSettings{}.captured_above_tilt_deg);
        // Held where it was, not pushed off: within 40 mm of its start.
        EXPECT_LT(std::hypot(c.ball_end.x - c.ball_start.x, c.ball_end.y - c.ball_start.y), 40.0);
        // Under the chin.
        EXPECT_TRUE(c.touch.chin) << "ahead " << ahead << " left " << left;
        EXPECT_FALSE(c.touch.leg);
      }
    }
  }
}

TEST(CaptureMotion, TheHeadAloneCannotReachABallInFrontOfTheChestFromAHighFront) {
  // The capture lowers only the head and the legs stop in the gait's stance, so whether the chin
  // reaches the ball is the gait's posture (docs/acquisition.md, "The motions"). Standing on the
  // hand-tuned gait's stance (rear J1 120 mm up) with the ball 75 and 90 mm ahead of the neck
  // base: from a front of 110 and 120 mm the chin traps it; at the space's 130 mm bound it at
  // most grazes it and the tilt goes within 1 deg of its command (measured: the last front that
  // still traps it is 125-127 mm).
  for (double front_cm : {11.0, 12.0, 13.0}) {
    GaitParams g = gait();
    g.front_body_height = front_cm;
    for (double ahead : {75.0, 90.0}) {
      const Capture c = standing_capture(0, 0, 0, ahead, 0, 0, {}, g);
      if (front_cm < 12.5) {
        EXPECT_TRUE(c.captured) << "front " << front_cm << " ahead " << ahead << " tilt "
                                << c.tilt_deg;
        EXPECT_TRUE(c.touch.chin) << "front " << front_cm << " ahead " << ahead;
      } else {
        EXPECT_FALSE(c.captured) << "front " << front_cm << " ahead " << ahead << " tilt "
                                 << c.tilt_deg;
        EXPECT_LT(c.tilt_deg, -74.0) << "front " << front_cm << " ahead " << ahead;
      }
    }
  }
}

TEST(CaptureMotion, NoBallIsNeverSensedInFiftyTries) {
  // Random poses, starting head tilts and walking speeds (the walk carries on into the motion);
  // the ball lies in a far corner, out of reach.
  Rng rng(Seed(20260512));
  RobotOptions quick;
  quick.settle_s = 0.05;
  for (int i = 0; i < 50; ++i) {
    Robot robot(field(), quick);
    WalkEngine engine(gait());
    JointAngles stance = engine.stance(default_stance());
    stance[JointId::neck_tilt] = rng.uniform(-70, 0);
    const double x = rng.uniform(-1200, 1200), y = rng.uniform(-700, 700);
    robot.reset(x, y, rng.uniform(-180, 180), stance, x > 0 ? -2000 : 2000, y > 0 ? -1300 : 1300);
    engine.command({rng.uniform(0, 1), rng.uniform(-0.5, 0.5), 0});
    for (int f = 0; f < 25; ++f) {
      engine.step(robot);
      robot.step_frame();
    }
    CaptureMotion m(gait());
    m.start(robot, &engine);
    while (!m.step(robot)) robot.step_frame();
    EXPECT_FALSE(m.captured()) << "try " << i << ": tilt " << m.sensed_tilt_deg();
    EXPECT_LT(m.sensed_tilt_deg(), -73.0) << "try " << i;
  }
}

TEST(CaptureMotion, ABall250MmAwayIsNotCaptured) {
  for (double left : {0.0, 30.0}) {
    const Capture c = standing_capture(0, 0, 0, 250, left, -30);
    EXPECT_FALSE(c.captured) << "tilt " << c.tilt_deg;
    EXPECT_LT(c.tilt_deg, -73.0);
    // The head came down short of it: it was neither trapped nor drawn in.
    EXPECT_GT(c.ball_end.x, 67.5 + 250 - 10);
    EXPECT_FALSE(c.touch.torso || c.touch.head || c.touch.chin || c.touch.leg);
  }
}

TEST(CaptureMotion, TheHeadWaitsForItsDelayThenGoesDown) {
  Robot robot(field());
  JointAngles stance = WalkEngine(gait()).stance(default_stance());
  stance[JointId::neck_tilt] = -30;
  stance[JointId::head_nod] = -15;
  robot.reset(0, 0, 0, stance, 2000, 1300);
  CaptureSettings s;
  s.head_delay_s = 0.3;
  CaptureMotion m(gait(), s);
  m.start(robot);
  double t = 0;
  while (!m.step(robot)) {
    const JointAngles& target = robot.servos().targets();
    if (t < 0.3 - 1e-9) {
      EXPECT_DOUBLE_EQ(target[JointId::neck_tilt], -30) << "t " << t;
      EXPECT_DOUBLE_EQ(target[JointId::head_nod], -15) << "t " << t;
    } else {
      EXPECT_DOUBLE_EQ(target[JointId::neck_tilt], -75) << "t " << t;
      EXPECT_DOUBLE_EQ(target[JointId::head_nod], 0) << "t " << t;
    }
    robot.step_frame();
    t += RobotModel::kFrameSeconds;
  }
  EXPECT_FALSE(m.captured());
  EXPECT_LT(m.sensed_tilt_deg(), -73.0);
}

TEST(CaptureMotion, AHeadSetDownOnTheTopOfABallFurtherOutStallsTheTiltToo) {
  // The crawl's capture under the crouch (docs/results/acquisition.md): a ball 125 mm ahead of
  // the neck base, a head's reach out and clear of the chest, with the head at the tracker's -40
  // deg. With the crouch the head is down before the crouch ends, the crouch sets it on the
  // ball's top and pushes the tilt back above the threshold: the paper's rule senses a capture
  // though the ball is not under the chin. With the head lowered only after the crouch it is
  // sensed as well.
  for (const double delay : {0.0, 0.4}) {
    CaptureSettings s;
    s.crouch = true;
    s.head_delay_s = delay;
    const Capture c = standing_capture(0, 0, 0, 125, 0, -40, s);
    EXPECT_TRUE(c.captured) << "delay " << delay << " tilt " << c.tilt_deg;
    EXPECT_GT(c.tilt_deg, -70.0) << "delay " << delay;
    EXPECT_GT(c.ball_end.x, 170.0) << "delay " << delay << ": not drawn in to the chest";
    // Out in front of the chest, not against it.
    EXPECT_FALSE(c.touch.torso) << "delay " << delay;
    EXPECT_TRUE(c.touch.head || c.touch.chin) << "delay " << delay;
  }
  // Without the crouch (the default) the head comes down in its arc onto the back of the same
  // ball from this 110 mm front and stops 4-5 deg short of its command: a stall the paper's rule
  // reads as a capture too, with the ball still out in front, pressed less than under the
  // crouch. The tilt sensor cannot tell it from a chin trap (the records' captured_under_chin
  // can).
  const Capture c = standing_capture(0, 0, 0, 125, 0, -40);
  EXPECT_TRUE(c.captured) << "tilt " << c.tilt_deg;
  EXPECT_LT(c.tilt_deg, -69.0);
  EXPECT_GT(c.ball_end.x, 170.0);
  EXPECT_FALSE(c.touch.torso);
  EXPECT_TRUE(c.touch.head || c.touch.chin);
}

TEST(WalkIntoBall, WithoutLoweringTheHeadTheRobotPushesTheBallAway) {
  Robot robot(field());
  WalkEngine engine(gait());
  JointAngles stance = engine.stance(default_stance());
  stance[JointId::neck_tilt] = -40;  // looking down at the ball from the start
  robot.reset(-1000, 0, 0, stance, -600, 0);
  engine.command({1, 0, 0});
  double closest_mm = 1e9;
  for (int f = 0; f < 750; ++f) {  // 6 s
    engine.step(robot);
    robot.step_frame();
    const Vec3mm b = ball_in_body(robot);
    closest_mm = std::min(closest_mm, b.x);
  }
  const Robot::BallState b = robot.ball();
  // The robot reached it (the ball's centre came within 15 mm of where it rests against the
  // chest's slope, x = 121 at walking height), and the ball went on ahead of the robot: at
  // least 300 mm beyond where it lay.
  EXPECT_LT(closest_mm, 121 + 15);
  EXPECT_GT(b.x_mm, -600 + 300);
  EXPECT_FALSE(robot.fallen());
}

TEST(KickMotion, SendsACapturedBallOutToTheSideAsked) {
  for (Side side : {Side::left, Side::right}) {
    Robot robot(field());
    robot.reset(0, 0, 90, WalkEngine(gait()).stance(default_stance()), 0, 67.5 + 80);
    CaptureMotion m(gait());
    m.start(robot);
    while (!m.step(robot)) robot.step_frame();
    ASSERT_TRUE(m.captured());
    KickMotion k;
    k.start(robot, side);
    while (!k.step(robot)) robot.step_frame();
    for (int f = 0; f < 125; ++f) robot.step_frame();
    const Vec3mm b = ball_in_body(robot);
    const double s = side == Side::left ? 1.0 : -1.0;
    EXPECT_GT(s * b.y, 100.0) << "ball at body (" << b.x << ", " << b.y << ")";
    EXPECT_FALSE(robot.fallen());
  }
}

TEST(TurnMotion, TurnsHalfATurnInPlace) {
  for (double sign : {1.0, -1.0}) {
    Robot robot(field());
    robot.reset(0, 0, 0, WalkEngine(gait()).stance(default_stance()), 1500, 1000);
    TurnMotion t(gait(), 180, sign);
    t.start(robot);
    int frames = 0;
    while (!t.step(robot)) {
      robot.step_frame();
      ++frames;
    }
    const TorsoPose p = robot.torso_pose();
    EXPECT_NEAR(sign * t.turned_deg(), 180, 20);
    EXPECT_NEAR(std::abs(p.heading_deg), 180, 20);
    EXPECT_LT(std::hypot(p.x_mm, p.y_mm), 150);  // in place, more or less
    EXPECT_LT(frames * RobotModel::kFrameSeconds, 10.0);
  }
}

}  // namespace
}  // namespace laylearn
