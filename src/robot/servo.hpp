// The servo layer: per 8 ms frame, each joint's commanded angle moves toward its target by at
// most the joint's speed limit; MuJoCo's position actuators then track the command.
#pragma once

#include "robot/joints.hpp"

namespace laylearn {

class ServoBank {
 public:
  // Starts with command = target = `pose`, clamped to the joint limits.
  explicit ServoBank(const JointAngles& pose);

  // Targets are clamped to the joint limits, as Sony's software does; a non-finite target
  // throws std::invalid_argument.
  void set_target(JointId j, double deg);
  void set_targets(const JointAngles& targets);
  void reset(const JointAngles& pose);

  // Advances the commands by one frame of `frame_s` seconds.
  void step(double frame_s);

  const JointAngles& targets() const { return target_; }
  const JointAngles& commands() const { return command_; }

 private:
  JointAngles target_, command_;
};

double clamp_to_limits(JointId j, double deg);  // throws on a non-finite angle

}  // namespace laylearn
