#include "robot/locus.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace laylearn {
namespace {

// A gait with round numbers so the expected positions can be worked out by hand.
GaitParams round_gait() {
  GaitParams g;
  g.front_locus_height = 2.0;  // 20 mm lift
  g.front_locus_x = 1.0;       // 10 mm outward
  g.front_locus_y = 3.0;       // 30 mm forward
  g.rear_locus_height = 3.0;   // 30 mm lift
  g.rear_locus_x = 0.0;
  g.rear_locus_y = -2.0;       // 20 mm back
  g.locus_length = 6.0;        // 60 mm stroke
  g.skew_multiplier = 0.5;
  g.front_body_height = 10.0;  // 100 mm -> foot-ball centre 87 mm below J1
  g.rear_body_height = 11.0;   // 110 mm -> 97 mm below J1
  g.locus_time = 0.5;
  g.ground_fraction = 0.6;
  return g;
}

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  EXPECT_NEAR(a.x(), b.x(), 1e-9);
  EXPECT_NEAR(a.y(), b.y(), 1e-9);
  EXPECT_NEAR(a.z(), b.z(), 1e-9);
}

TEST(Locus, CentresSitAtTheOffsetsAndBodyHeights) {
  const GaitParams g = round_gait();
  expect_near(locus_centre_mm(g, Leg::LF), {65 + 30, 67.2 + 10, -87});
  expect_near(locus_centre_mm(g, Leg::RF), {65 + 30, -(67.2 + 10), -87});
  expect_near(locus_centre_mm(g, Leg::LH), {-65 - 20, 67.2, -97});
  expect_near(locus_centre_mm(g, Leg::RH), {-65 - 20, -67.2, -97});
}

TEST(Locus, StanceSweepsTheStrokeBackwardOnTheGround) {
  const GaitParams g = round_gait();
  const WalkCommand full{1.0, 0.0, 0.0};
  // LF has phase offset 0: touch-down at phase 0 at the front of the stroke (+30 mm), lift-off
  // at phase 0.6 at the back (-30 mm), halfway (phase 0.3) at the centre; always at z = -87.
  expect_near(foot_target_mm(g, full, Leg::LF, 0.0), {95 + 30, 77.2, -87});
  expect_near(foot_target_mm(g, full, Leg::LF, 0.3), {95, 77.2, -87});
  expect_near(foot_target_mm(g, full, Leg::LF, 0.45), {95 - 15, 77.2, -87});
  EXPECT_TRUE(on_ground(g, Leg::LF, 0.59));
  EXPECT_FALSE(on_ground(g, Leg::LF, 0.61));
}

TEST(Locus, SwingIsAHalfEllipseOfTheLocusHeight) {
  const GaitParams g = round_gait();
  const WalkCommand full{1.0, 0.0, 0.0};
  // Swing from phase 0.6 to 1.0; its middle (0.8) is the top: centre x, lifted 20 mm.
  expect_near(foot_target_mm(g, full, Leg::LF, 0.8), {95, 77.2, -87 + 20});
  // A quarter into the swing (v = 0.25): x = -30 cos(pi/4), z = 20 sin(pi/4).
  const double v = 0.25, phase = 0.6 + 0.4 * v;
  expect_near(foot_target_mm(g, full, Leg::LF, phase),
              {95 - 30 * std::cos(std::numbers::pi * v), 77.2, -87 + 20 * std::sin(std::numbers::pi * v)});
  // The hind legs lift by their own height (30 mm).
  expect_near(foot_target_mm(g, full, Leg::RH, 0.8), {-85, -67.2, -97 + 30});
}

TEST(Locus, DiagonalPairsInPhaseAndPairsHalfACycleApart) {
  const GaitParams g = round_gait();
  const WalkCommand full{1.0, 0.0, 0.0};
  for (double phase = 0; phase < 1.0; phase += 0.01) {
    EXPECT_EQ(on_ground(g, Leg::LF, phase), on_ground(g, Leg::RH, phase));
    EXPECT_EQ(on_ground(g, Leg::RF, phase), on_ground(g, Leg::LH, phase));
    // RF at phase p is where LF is at p + 0.5, mirrored in y.
    Eigen::Vector3d rf = foot_target_mm(g, full, Leg::RF, phase);
    Eigen::Vector3d lf = foot_target_mm(g, full, Leg::LF, phase + 0.5);
    EXPECT_NEAR(rf.x(), lf.x(), 1e-9);
    EXPECT_NEAR(rf.y(), -lf.y(), 1e-9);
    EXPECT_NEAR(rf.z(), lf.z(), 1e-9);
  }
}

TEST(Locus, TurningStrokesAlongTheTangentAndNeverExceedsTheLength) {
  const GaitParams g = round_gait();
  // Turning in place to the left: each stroke is perpendicular to the foot's radius, 0.5 x 60 mm.
  for (Leg leg : kLegs) {
    const Eigen::Vector2d d = stroke_mm(g, {0.0, 1.0, 0.0}, leg);
    const Eigen::Vector3d c = locus_centre_mm(g, leg);
    EXPECT_NEAR(d.norm(), 30.0, 1e-9);
    EXPECT_NEAR(d.dot(Eigen::Vector2d(c.x(), c.y())), 0.0, 1e-9);
    // Counter-clockwise: the cross product of radius and stroke points up.
    EXPECT_GT(c.x() * d.y() - c.y() * d.x(), 0.0);
    EXPECT_LE(stroke_mm(g, {1.0, 1.0, 1.0}, leg).norm(), 60.0 + 1e-9);
  }
  // Backward walking reverses the stroke.
  EXPECT_NEAR(stroke_mm(g, {-1.0, 0.0, 0.0}, Leg::LF).x(), -60.0, 1e-9);
}

TEST(GaitParams, RoundTripsThroughAPolicyByName) {
  std::vector<Dimension> dims;
  for (const auto& n : GaitParams::names()) dims.push_back({n, "", 1.0, 0.1, -100, 100});
  ParameterSpace space(dims);
  GaitParams g = round_gait();
  GaitParams back = GaitParams::from_policy(space, g.to_policy(space));
  EXPECT_EQ(back.locus_length, 6.0);
  EXPECT_EQ(back.ground_fraction, 0.6);
  EXPECT_EQ(back.rear_locus_y, -2.0);
  ParameterSpace small({{"locus_length", "", 1, 1, 0, 2}});
  EXPECT_THROW(GaitParams::from_policy(small, small.initial()), std::invalid_argument);
}

}  // namespace
}  // namespace laylearn
