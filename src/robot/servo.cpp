#include "robot/servo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace laylearn {

double clamp_to_limits(JointId j, double deg) {
  const JointInfo& info = joint_info(j);
  // A NaN target would poison the simulation; it is a caller's bug, not a servo state.
  if (!std::isfinite(deg))
    throw std::invalid_argument("servo target for " + std::string(info.name) + " is not finite");
  return std::clamp(deg, info.lower_deg, info.upper_deg);
}

ServoBank::ServoBank(const JointAngles& pose) { reset(pose); }

void ServoBank::reset(const JointAngles& pose) {
  for (std::size_t i = 0; i < kNumJoints; ++i)
    target_.deg[i] = clamp_to_limits(joint_at(i), pose.deg[i]);
  command_ = target_;
}

void ServoBank::set_target(JointId j, double deg) { target_[j] = clamp_to_limits(j, deg); }

void ServoBank::set_targets(const JointAngles& targets) {
  for (std::size_t i = 0; i < kNumJoints; ++i) set_target(joint_at(i), targets.deg[i]);
}

void ServoBank::step(double frame_s) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const double max_step = joint_info(joint_at(i)).max_speed_deg_s * frame_s;
    command_.deg[i] += std::clamp(target_.deg[i] - command_.deg[i], -max_step, max_step);
  }
}

}  // namespace laylearn
