#include "robot/walk_measure.hpp"

#include <cmath>
#include <numbers>

#include "core/rng.hpp"
#include "robot/localisation.hpp"
#include "robot/robot.hpp"
#include "robot/walk_engine.hpp"

namespace laylearn {

WalkMeasurement measure_walk(std::shared_ptr<const RobotModel> model, const GaitParams& gait,
                             const WalkRequest& req) {
  constexpr double kRad = std::numbers::pi / 180.0;
  Rng rng(Seed(req.seed).child("gait walk"));
  WalkEngine walk(gait);
  JointAngles stance = walk.stance(default_stance());
  for (std::size_t i = 0; i < 3 * kNumLegs; ++i) stance.deg[i] += rng.uniform(-1, 1);
  Robot robot(std::move(model));
  robot.reset(0, 0, rng.uniform(-5, 5), stance);
  const TorsoPose p0 = robot.torso_pose();
  walk.command(req.command);
  WalkMeasurement m;
  double heading = p0.heading_deg, turned = 0;
  TorsoPose warm = p0;
  bool warmed = false;
  double t_warm = 0;
  const auto frames = static_cast<long>(std::lround(req.seconds / RobotModel::kFrameSeconds));
  for (long f = 0; f < frames; ++f) {
    walk.step(robot);
    robot.step_frame();
    const TorsoPose p = robot.torso_pose();
    turned += wrap_deg(p.heading_deg - heading);
    heading = p.heading_deg;
    if (!warmed && robot.time_s() >= req.warm_up_s) {
      warm = p;
      t_warm = robot.time_s();
      warmed = true;
    }
    if (robot.fallen()) {
      m.fell = true;
      break;
    }
  }
  const TorsoPose p1 = robot.torso_pose();
  const double c = std::cos(p0.heading_deg * kRad), s = std::sin(p0.heading_deg * kRad);
  if (warmed && robot.time_s() > t_warm) {
    const double dx = p1.x_mm - warm.x_mm, dy = p1.y_mm - warm.y_mm;
    m.speed_mm_s = (dx * c + dy * s) / (robot.time_s() - t_warm);
  }
  m.lateral_drift_mm = -(p1.x_mm - p0.x_mm) * s + (p1.y_mm - p0.y_mm) * c;
  m.heading_change_deg = turned;
  m.seconds = robot.time_s();
  m.clamped_targets = walk.report().clamped_targets;
  m.warnings = robot.warnings();
  return m;
}

}  // namespace laylearn
