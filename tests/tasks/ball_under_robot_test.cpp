// The "ball under the robot" rule (docs/acquisition.md): the ball's centre inside the belly's
// footprint (-115 < x < 95 mm, |y| < 70 mm in the body frame) for more than a second without a
// break. Checked on hand-placed balls around a standing robot and on hand-made time lines.
#include <gtest/gtest.h>

#include <cmath>

#include "robot/robot.hpp"
#include "tasks/acquisition_summary.hpp"
#include "tasks/ball_under_robot.hpp"

namespace laylearn {
namespace {

TEST(BallUnderRobot, TheFootprintIsTheTorsosInTheBodyFrame) {
  const BallUnderRobotDetector d;
  EXPECT_TRUE(d.inside({0, 0, -60}));
  EXPECT_TRUE(d.inside({94, 69, -60}));
  EXPECT_TRUE(d.inside({-114, -69, -60}));
  EXPECT_FALSE(d.inside({96, 0, -60}));    // in front of the belly, under the sloped chest
  EXPECT_FALSE(d.inside({115, 0, -75}));   // resting against the chest
  EXPECT_FALSE(d.inside({-116, 0, -60}));  // behind the rear
  EXPECT_FALSE(d.inside({0, 71, -60}));    // beside the legs
  EXPECT_FALSE(d.inside({0, -71, -60}));
}

TEST(BallUnderRobot, CountsOnlyAnUnbrokenStretchOfMoreThanASecond) {
  const double dt = 0.008;
  BallUnderRobotDetector d;
  for (int i = 0; i < 120; ++i) d.update({0, 0, -60}, dt);  // 0.96 s inside
  d.update({300, 0, -60}, dt);                              // out once
  for (int i = 0; i < 120; ++i) d.update({0, 0, -60}, dt);  // 0.96 s again
  EXPECT_FALSE(d.detected());
  EXPECT_NEAR(d.longest_s(), 0.96, 1e-9);
  for (int i = 0; i < 6; ++i) d.update({0, 0, -60}, dt);  // now 1.008 s unbroken
  EXPECT_TRUE(d.detected());
  d.reset();
  EXPECT_FALSE(d.detected());
  EXPECT_EQ(d.longest_s(), 0.0);
}

TEST(BallUnderRobot, HandPlacedBallsAroundAStandingRobot) {
  static const auto model = RobotModel::load(default_scene_path());
  Robot robot(model);
  robot.reset(300, -200, 30, default_stance(), 1500, 900);
  const BallUnderRobotDetector d;
  const double h = 30 * M_PI / 180;
  // A body-frame (x, y) at ball height, in world coordinates.
  const auto place = [&](double bx, double by) {
    robot.place_ball(300 + bx * std::cos(h) - by * std::sin(h),
                     -200 + bx * std::sin(h) + by * std::cos(h));
    return robot.ball_in_body_mm();
  };
  const Vec3mm under = place(10, 0);
  EXPECT_NEAR(under.x, 10, 3);  // the torso stands almost level
  EXPECT_NEAR(under.y, 0, 1);
  EXPECT_TRUE(d.inside(under));
  EXPECT_TRUE(d.inside(place(80, 60)));
  EXPECT_FALSE(d.inside(place(120, 0)));  // against the chest's slope
  EXPECT_FALSE(d.inside(place(160, 0)));  // in front of the chest, where a capture traps it
  EXPECT_FALSE(d.inside(place(0, 120)));  // beside the robot
  EXPECT_FALSE(d.inside(place(-170, 0)));
}

TEST(AcquisitionSummary, CountsEveryOutcome) {
  const auto trial = [](bool ok, nlohmann::json detail) {
    TrialOutcome t;
    t.value = ok ? 1 : 0;
    t.robot_seconds = 10;
    t.detail = std::move(detail);
    return t;
  };
  const std::vector<TrialOutcome> trials = {
      trial(true, {{"near_wall", true}, {"attempted", true}, {"sensed_true_distance_mm", 56.0}}),
      trial(false, {{"near_wall", false}, {"timed_out", true}, {"ball_under_robot", true}}),
      trial(false, {{"attempted", true}, {"fell", true}, {"sensed_true_distance_mm", 60.0}}),
      trial(true, {{"attempted", true}, {"sensed_true_distance_mm", 126.0}}),
  };
  const AcquisitionSummary s = AcquisitionSummary::of(trials);
  EXPECT_EQ(s.trials, 4);
  EXPECT_EQ(s.successes, 2);
  EXPECT_EQ(s.near_wall_trials, 1);
  EXPECT_EQ(s.near_wall_successes, 1);
  EXPECT_EQ(s.attempts, 3);
  EXPECT_EQ(s.timeouts, 1);
  EXPECT_EQ(s.falls, 1);
  EXPECT_EQ(s.ball_under_robot, 1);
  // Captures only: the failed trial's close ball is not one, nor the head resting on one 126 mm
  // out.
  EXPECT_EQ(s.captures_under_chin, 1);
  EXPECT_DOUBLE_EQ(s.robot_seconds, 40);
  const auto j = s.to_json();
  EXPECT_EQ(j["open_field"]["trials"], 3);
  EXPECT_EQ(j["open_field"]["successes"], 1);
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 0.5);
  EXPECT_EQ(j["captures_under_chin"], 1);
  // Wilson's interval for 2 of 4 at z = 1.96 (hand-worked): 0.5 -+ 0.3750.
  EXPECT_NEAR(j["ci95"][0].get<double>(), 0.1500, 1e-4);
  EXPECT_NEAR(j["ci95"][1].get<double>(), 0.8500, 1e-4);
}

TEST(AcquisitionSummary, TheUnderChinFlagIsTheVerdictWhereTheRecordHasIt) {
  const auto capture = [](nlohmann::json detail) {
    TrialOutcome t;
    t.value = 1;
    t.detail = std::move(detail);
    return t;
  };
  const std::vector<TrialOutcome> trials = {
      capture({{"captured_under_chin", true}, {"sensed_true_distance_mm", 99.0}}),
      capture({{"captured_under_chin", false}, {"sensed_true_distance_mm", 50.0}}),
      capture({{"sensed_true_distance_mm", 100.0}}),  // an older record: the rule, at its bound
      capture({{"sensed_true_distance_mm", 100.1}}),
      capture(nlohmann::json::object()),
  };
  EXPECT_EQ(AcquisitionSummary::of(trials).captures_under_chin, 2);
}

}  // namespace
}  // namespace laylearn
