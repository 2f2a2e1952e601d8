#include "robot/kick_motion.hpp"

#include "robot/robot.hpp"

namespace laylearn {

void KickMotion::start(const Robot&, Side side) {
  side_ = side;
  t_ = 0;
  done_ = false;
}

bool KickMotion::step(Robot& robot) {
  if (done_) return true;
  const double s = side_ == Side::left ? 1.0 : -1.0;
  const KickSettings& k = settings_;
  if (t_ < k.lift_s) {
    robot.set_targets_deg({{JointId::neck_tilt, k.tilt_deg}, {JointId::head_nod, k.nod_deg}});
  } else if (t_ < k.lift_s + k.sweep_s) {
    robot.set_targets_deg({{JointId::neck_tilt, k.tilt_deg},
                           {JointId::head_nod, k.nod_deg},
                           {JointId::neck_pan, s * k.pan_deg}});
  } else {
    robot.set_targets_deg({{JointId::neck_tilt, k.recover_tilt_deg},
                           {JointId::head_nod, 0.0},
                           {JointId::neck_pan, 0.0}});
  }
  t_ += RobotModel::kFrameSeconds;
  done_ = t_ >= k.lift_s + k.sweep_s + k.recover_s - 1e-9;
  return done_;
}

}  // namespace laylearn
