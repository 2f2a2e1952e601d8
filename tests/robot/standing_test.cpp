// Standing still: the model is physically sound enough to stand on its own servos.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/rng.hpp"
#include "robot/robot.hpp"

namespace laylearn {
namespace {

std::shared_ptr<const RobotModel> scene() {
  static const auto m = RobotModel::load(flat_scene_path());
  return m;
}

TEST(Standing, TenSecondsOnTenSeedsWithoutFallingOrWarnings) {
  Robot robot(scene());
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng{Seed(seed)};
    JointAngles stance = default_stance();
    for (std::size_t i = 0; i < 12; ++i) stance.deg[i] += rng.uniform(-3, 3);
    robot.reset(rng.uniform(-500, 500), rng.uniform(-500, 500), rng.uniform(-180, 180), stance);
    double zmin = 1e9, zmax = -1e9;
    const int frames = static_cast<int>(10.0 / RobotModel::kFrameSeconds);
    for (int f = 0; f < frames; ++f) {
      robot.step_frame();
      const double z = robot.torso_pose().z_mm;
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
      ASSERT_FALSE(robot.fallen()) << "seed " << seed << " at " << robot.time_s() << " s";
    }
    EXPECT_NEAR(robot.time_s(), 10.0, 1e-9);
    EXPECT_LT(zmax - zmin, 3.0) << "seed " << seed;
    EXPECT_EQ(robot.warnings(), 0) << "seed " << seed;
    // The default stance puts the foot centres 112 mm below J1: the torso stands ~125 mm high.
    EXPECT_NEAR(0.5 * (zmin + zmax), 125.0, 4.0) << "seed " << seed;
    // Legs perturbed by up to 3 deg differ in length: the robot may rest on three of them.
    const auto paws = robot.paw_contacts();
    EXPECT_GE(std::count(paws.begin(), paws.end(), true), 3) << "seed " << seed;
  }
}

TEST(Standing, DefaultStanceRestsLevelOnAllFourPaws) {
  Robot robot(scene());
  robot.reset(0, 0, 30, default_stance());
  for (int f = 0; f < 250; ++f) robot.step_frame();
  const auto paws = robot.paw_contacts();
  EXPECT_EQ(std::count(paws.begin(), paws.end(), true), 4);
  EXPECT_FALSE(robot.chin_contact());
  const TorsoPose p = robot.torso_pose();
  EXPECT_NEAR(p.heading_deg, 30.0, 0.5);
  EXPECT_LT(p.tilt_deg, 2.0);
  EXPECT_NEAR(p.x_mm, 0.0, 3.0);
  EXPECT_NEAR(p.y_mm, 0.0, 3.0);
  const TorsoVelocity v = robot.torso_velocity();
  EXPECT_LT(std::abs(v.forward_mm_s) + std::abs(v.left_mm_s) + std::abs(v.vz_mm_s), 1.0);
}

TEST(Standing, StraightLegsStandTheTorsoOnTheFootBalls) {
  // At zero the foot-ball centres are 134.74 (front) and 135.78 (hind) mm below J1 and the
  // balls have radius 13: the torso origin stands 148.3 mm up, the longer hind legs pitching it
  // atan(1.04 / 129.4) = 0.46 deg nose-down (+ pitch).
  Robot robot(scene());
  robot.reset(0, 0, 0, zero_pose());
  for (int f = 0; f < 125; ++f) robot.step_frame();
  const TorsoPose p = robot.torso_pose();
  EXPECT_NEAR(p.z_mm, 148.3, 1.0);
  EXPECT_NEAR(p.pitch_deg, 0.46, 0.1);
  EXPECT_FALSE(robot.fallen());
  EXPECT_EQ(robot.warnings(), 0);
}

TEST(Standing, LegsStretchedForwardLeaveItLyingOnItsChestAndFallen) {
  // Rotators at 90 deg point every leg horizontally away from the body: reset lowers the robot
  // until its lowest geom (the chest block, 55 mm below J1) meets the floor.
  JointAngles flat = zero_pose();
  for (Leg leg : kLegs) flat[leg_joint(leg, 0)] = 90;
  Robot robot(scene());
  robot.reset(0, 0, 0, flat);
  EXPECT_EQ(robot.warnings(), 0);
  EXPECT_LT(robot.torso_pose().z_mm, 60.0);
  EXPECT_TRUE(robot.fallen()) << "a torso on the floor counts as fallen";
}

}  // namespace
}  // namespace laylearn
