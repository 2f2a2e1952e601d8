// The acquisition behaviour's senses on the simulated ERS-7 (docs/field-and-perception.md):
// with the head tracker's nod taking the first 15 degrees of a downward look, a ball the robot
// walks straight at stays in view closer than with the tilt-first split; and the capture
// settings are read from a task's capture: map with their ranges checked.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/seed.hpp"
#include "robot/gait_file.hpp"
#include "robot/perception_config.hpp"
#include "robot/robot.hpp"
#include "robot/walk_engine.hpp"
#include "tasks/acquisition_behaviour.hpp"
#include "tasks/ball_acquisition.hpp"

namespace laylearn {
namespace {

// Walks the learned gait at a ball 900 mm ahead (a capture_dist of 1 mm: it never lowers its
// head) and returns the nearest true BallDistance at which the camera still saw it, over the
// first 4 s.
double closest_seen_mm(double nod_first_deg, double ball_left_mm, std::uint64_t seed) {
  static const auto model = RobotModel::load(default_scene_path());
  Robot robot(model);
  const GaitParams gait = read_gait_file(configs_dir() + "/gait-learned.yaml");
  robot.reset(0, 0, 0, WalkEngine(gait).stance(default_stance()), 900, ball_left_mm);
  PerceptionConfig perception = load_perception_config(configs_dir() + "/perception.yaml");
  perception.head_tracker.nod_first_deg = nod_first_deg;
  const AcquisitionParams params{200, 0.8, 15, 1, 90};
  Rng a = ball_perception_rng(Seed(seed)), b = localisation_rng(Seed(seed)), c = imu_rng(Seed(seed));
  AcquisitionBehaviour behaviour(robot, gait, params, perception, BehaviourSettings{}, a, b, c);
  behaviour.begin_trial();
  double closest = 1e9;
  for (int f = 0; f < 500; ++f) {
    const BehaviourFrame frame = behaviour.step();
    if (frame.camera_frame && behaviour.percept().seen)
      closest = std::min(closest, behaviour.true_ball().distance_mm);
    robot.step_frame();
  }
  return closest;
}

TEST(AcquisitionBehaviour, TheNodFirstKeepsABallInViewCloser) {
  double nod_first = 0, tilt_first = 0;
  for (std::uint64_t k = 1; k <= 4; ++k) {
    const double left = -100.0 + 40.0 * static_cast<double>(k);
    nod_first = std::max(nod_first, closest_seen_mm(15, left, k));
    tilt_first += closest_seen_mm(0, left, k) / 4;
  }
  // The worst nod-first approach still sees the ball closer than the tilt-first average, by at
  // least 10 mm (measured: 43-50 mm against 62-87 mm, docs/field-and-perception.md).
  EXPECT_LT(nod_first + 10, tilt_first) << "nod-first worst " << nod_first << " mm, tilt-first mean "
                                        << tilt_first << " mm";
}

TEST(CaptureSettings, ReadFromTheTasksCaptureMap) {
  const CaptureSettings c = read_capture_settings(ConfigNode::parse(
      "{crouch: false, walk_on_s: 0.1, lower_s: 0.15, head_delay_s: 0.25, nod_command_deg: 5, "
      "settle_s: 0.7}",
      "t.yaml"));
  EXPECT_DOUBLE_EQ(c.head_delay_s, 0.25);
  EXPECT_FALSE(c.crouch);
  EXPECT_DOUBLE_EQ(c.walk_on_s, 0.1);
  EXPECT_DOUBLE_EQ(c.lower_s, 0.15);
  EXPECT_DOUBLE_EQ(c.nod_command_deg, 5);
  EXPECT_DOUBLE_EQ(c.settle_s, 0.7);
  EXPECT_DOUBLE_EQ(c.tilt_command_deg, -75);  // the default
  for (const char* bad :
       {"{nod_command_deg: 60}", "{walk_on_s: -1}", "{settle_s: 0.3}", "{crouch: 3}", "{chin: 1}",
        "{head_delay_s: -0.1}", "{head_delay_s: 0.8}"}) {
    EXPECT_THROW(read_capture_settings(ConfigNode::parse(bad, "t.yaml")), InputError) << bad;
  }
}

}  // namespace
}  // namespace laylearn
