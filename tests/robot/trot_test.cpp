// The legs can trot: a plain half-ellipse trot through the IK (0.5 s cycle, diagonal pairs half
// a cycle apart) is tracked by the servos without falling, and a longer stride carries the
// robot forward. (The real walk engine and its 12 parameters come later; this is a check of the
// body, its servos and its IK.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "robot/robot.hpp"

namespace laylearn {
namespace {

struct TrotResult {
  double forward_mm, max_lag_deg;
  bool fell;
  int warnings;
};

TrotResult trot(double stride_mm, double seconds) {
  static const auto model = RobotModel::load(flat_scene_path());
  constexpr double kPeriod = 0.5, kLift = 20;
  const auto targets = [&](double t) {
    JointAngles a = default_stance();
    for (Leg leg : kLegs) {
      const bool pair_a = leg == Leg::LF || leg == Leg::RH;
      const double phase = std::fmod(t / kPeriod + (pair_a ? 0.0 : 0.5), 1.0);
      const LegGeometry& g = leg_geometry(leg);
      Vec3mm p{g.j1.x + (is_front(leg) ? 10.0 : -5.0), g.side_sign * 72.0,
               is_front(leg) ? -105.0 : -112.0};
      if (phase < 0.5) {
        p.x += stride_mm / 2 - stride_mm * phase / 0.5;  // stance: the foot sweeps back
      } else {
        // swing: lift quickly (a foot dragged forward along the carpet brakes the body), carry
        // the foot forward on a smooth (cosine) profile, set it down
        const double s = (phase - 0.5) / 0.5;
        p.x += -stride_mm / 2 + stride_mm * (0.5 - 0.5 * std::cos(std::numbers::pi * s));
        p.z += kLift * std::min(1.0, 3 * std::sin(std::numbers::pi * s));
      }
      const IkResult r = leg_ik(leg, p);
      EXPECT_TRUE(r.ok()) << r.message;
      a[leg_joint(leg, 0)] = r.angles.rotator_deg;
      a[leg_joint(leg, 1)] = r.angles.elevator_deg;
      a[leg_joint(leg, 2)] = r.angles.knee_deg;
    }
    return a;
  };
  Robot robot(model);
  robot.reset(0, 0, 0, targets(0));
  const double x0 = robot.torso_pose().x_mm;
  TrotResult out{0, 0, false, 0};
  const int frames = static_cast<int>(std::lround(seconds / RobotModel::kFrameSeconds));
  for (int f = 0; f < frames; ++f) {
    robot.set_targets_deg(targets(robot.time_s() + RobotModel::kFrameSeconds));
    robot.step_frame();
    const JointAngles q = robot.joint_positions_deg();
    for (std::size_t i = 0; i < 12; ++i)
      out.max_lag_deg =
          std::max(out.max_lag_deg, std::abs(q.deg[i] - robot.servos().commands().deg[i]));
    out.fell = out.fell || robot.fallen();
  }
  out.forward_mm = robot.torso_pose().x_mm - x0;
  out.warnings = robot.warnings();
  return out;
}

TEST(Trot, TrottingInPlaceForwardAndBackwardIsTrackedWithoutFalling) {
  const TrotResult in_place = trot(0, 5);
  const TrotResult forward = trot(60, 5);
  const TrotResult backward = trot(-60, 5);
  for (const TrotResult* r : {&in_place, &forward, &backward}) {
    EXPECT_FALSE(r->fell);
    EXPECT_EQ(r->warnings, 0);
    EXPECT_LT(r->max_lag_deg, 15.0);  // the servos keep up with a 0.5 s cycle
  }
  // A 60 mm stride in a 0.25 s stance is nominally 240 mm/s, 1200 mm in 5 s; feet slip and the
  // body rocks, so less, but most of it in either direction.
  EXPECT_GT(forward.forward_mm - in_place.forward_mm, 600.0);
  EXPECT_LT(backward.forward_mm - in_place.forward_mm, -600.0);
  std::printf("5 s trot: in place %.0f mm, forward %.0f mm, backward %.0f mm, max lag %.1f deg\n",
              in_place.forward_mm, forward.forward_mm, backward.forward_mm, forward.max_lag_deg);
}

}  // namespace
}  // namespace laylearn
