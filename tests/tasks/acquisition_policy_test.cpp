#include "tasks/acquisition_policy.hpp"

#include <gtest/gtest.h>

namespace laylearn {
namespace {

// Table III's initial policy: slowdown at 200 mm to 0.8, capture within 15 deg and 110 mm,
// turn in place from 90 deg.
const AcquisitionParams kInitial{200, 0.8, 15, 110, 90};

BallPerceptF2 ball(double angle, double dist) { return {true, angle, dist}; }

TEST(ApproachDecider, FollowsFigureFourInOrder) {
  ApproachDecider d(kInitial);
  EXPECT_EQ(d.step({false, 0, 0}), ApproachAction::kSearch);
  EXPECT_EQ(d.step(ball(10, 900)), ApproachAction::kWalkFast);
  EXPECT_EQ(d.step(ball(-95, 900)), ApproachAction::kTurnInPlace);
  EXPECT_EQ(d.step(ball(10, 200.5)), ApproachAction::kWalkFast);
  EXPECT_EQ(d.step(ball(10, 200)), ApproachAction::kWalkSlow);
  // Near enough but outside the capture angle: keep walking (slowly) toward it.
  EXPECT_EQ(d.step(ball(20, 100)), ApproachAction::kWalkSlow);
  EXPECT_EQ(d.step(ball(-15, 110)), ApproachAction::kCapture);
}

TEST(ApproachDecider, SlowPhaseLastsUntilTheCaptureAttempt) {
  ApproachDecider d(kInitial);
  EXPECT_EQ(d.step(ball(0, 150)), ApproachAction::kWalkSlow);
  EXPECT_TRUE(d.slowed());
  EXPECT_EQ(d.step(ball(0, 400)), ApproachAction::kWalkSlow);
}

TEST(ApproachDecider, CaptureMayBeginAtOnceWhenTheBallIsAlreadyClose) {
  ApproachDecider d(kInitial);
  EXPECT_EQ(d.step(ball(5, 90)), ApproachAction::kCapture);
}

TEST(ApproachCommand, WalksTowardTheBallAtTheLearnedSpeeds) {
  const auto fast = approach_command(kInitial, ApproachAction::kWalkFast, ball(15, 500));
  EXPECT_DOUBLE_EQ(fast.forward, 1.0);
  EXPECT_DOUBLE_EQ(fast.turn, 0.5);  // 15 deg over the 30 deg gain
  const auto slow = approach_command(kInitial, ApproachAction::kWalkSlow, ball(-60, 150));
  EXPECT_DOUBLE_EQ(slow.forward, 0.8);
  EXPECT_DOUBLE_EQ(slow.turn, -1.0);
  const auto spin = approach_command(kInitial, ApproachAction::kTurnInPlace, ball(-120, 300));
  EXPECT_DOUBLE_EQ(spin.forward, 0.0);
  EXPECT_DOUBLE_EQ(spin.turn, -1.0);
  const auto stop = approach_command(kInitial, ApproachAction::kCapture, ball(3, 100));
  EXPECT_EQ(stop, (WalkCommand{0, 0, 0}));
}

TEST(AcquisitionParams, ReadsTheFiveParametersByName) {
  ParameterSpace space({{"turn_cutoff", "deg", 90, 10, 0, 180},
                        {"capture_dist", "mm", 110, 10, 0, 400},
                        {"capture_angle", "deg", 15, 5, 0, 90},
                        {"slowdown_factor", "", 0.8, 0.05, 0, 1},
                        {"slowdown_dist", "mm", 200, 10, 0, 1000}});
  const auto p = AcquisitionParams::from_policy(space, space.initial());
  EXPECT_EQ(p.slowdown_dist, 200);
  EXPECT_EQ(p.slowdown_factor, 0.8);
  EXPECT_EQ(p.capture_angle, 15);
  EXPECT_EQ(p.capture_dist, 110);
  EXPECT_EQ(p.turn_cutoff, 90);
}

}  // namespace
}  // namespace laylearn
