#include "robot/capture_motion.hpp"

#include <algorithm>

#include "robot/kinematics.hpp"
#include "robot/locus.hpp"
#include "robot/robot.hpp"

namespace laylearn {

JointAngles capture_crouch(const GaitParams& gait, const CaptureSettings& s,
                           const JointAngles& others) {
  JointAngles out = others;
  const JointAngles fallback = default_stance();
  for (Leg leg : kLegs) {
    Eigen::Vector3d c = locus_centre_mm(gait, leg);
    if (s.crouch) c.z() = is_front(leg) ? -s.front_foot_drop_mm : -s.hind_foot_drop_mm;
    const IkResult r = leg_ik(leg, {c.x(), c.y(), c.z()});
    for (int k = 0; k < 3; ++k) {
      const JointId j = leg_joint(leg, k);
      if (r.ok()) {
        out[j] = k == 0 ? r.angles.rotator_deg : k == 1 ? r.angles.elevator_deg : r.angles.knee_deg;
      } else {
        out[j] = fallback[j];
      }
    }
  }
  out[JointId::neck_tilt] = s.tilt_command_deg;
  out[JointId::head_nod] = s.nod_command_deg;
  out[JointId::neck_pan] = 0;
  return out;
}

CaptureMotion::CaptureMotion(const GaitParams& gait, CaptureSettings settings)
    : gait_(gait), settings_(settings) {}

void CaptureMotion::start(const Robot& robot, WalkEngine* walk) {
  walk_ = walk;
  from_ = robot.servos().targets();
  crouch_ = capture_crouch(gait_, settings_, from_);
  hold_tilt_deg_ = from_[JointId::neck_tilt];
  hold_nod_deg_ = from_[JointId::head_nod];
  hold_pan_deg_ = from_[JointId::neck_pan];
  lowering_ = walk_ == nullptr || settings_.walk_on_s <= 0;
  t_ = 0;
  done_ = captured_ = false;
  sensed_tilt_deg_ = 0;
}

bool CaptureMotion::step(Robot& robot) {
  if (done_) return true;
  // The head is commanded all the way down once head_delay_s has passed (its servo's speed
  // limit paces it), holding the tracker's last targets until then; the legs blend from the
  // walk's last targets into the crouch.
  const bool head_down = t_ >= settings_.head_delay_s - 1e-9;
  const double tilt = head_down ? settings_.tilt_command_deg : hold_tilt_deg_;
  const double nod = head_down ? settings_.nod_command_deg : hold_nod_deg_;
  const double pan = head_down ? 0.0 : hold_pan_deg_;
  if (!lowering_ && t_ >= settings_.walk_on_s - 1e-9) {
    lowering_ = true;
    from_ = robot.servos().targets();
  }
  if (!lowering_) {
    robot.set_targets_deg(
        {{JointId::neck_tilt, tilt}, {JointId::head_nod, nod}, {JointId::neck_pan, pan}});
    walk_->step(robot);
    t_ += RobotModel::kFrameSeconds;
    return false;
  }
  const double since = t_ - (walk_ != nullptr ? settings_.walk_on_s : 0.0);
  const double a = settings_.lower_s > 0 ? std::min(1.0, since / settings_.lower_s) : 1.0;
  JointAngles target = crouch_;
  for (Leg leg : kLegs) {
    for (int k = 0; k < 3; ++k) {
      const JointId j = leg_joint(leg, k);
      target[j] = from_[j] + a * (crouch_[j] - from_[j]);
    }
  }
  target[JointId::neck_tilt] = tilt;
  target[JointId::head_nod] = nod;
  target[JointId::neck_pan] = pan;
  robot.set_targets_deg(target);
  t_ += RobotModel::kFrameSeconds;
  if (t_ >= settings_.settle_s - 1e-9) {
    sensed_tilt_deg_ = robot.head_tilt_deg();
    captured_ = sensed_tilt_deg_ > settings_.captured_above_tilt_deg;
    done_ = true;
  }
  return done_;
}

}  // namespace laylearn
