// Smooths the robot's noisy self-localisation over time, as a robot's own localisation filter
// would: an exponential moving average of position and of the heading's unit vector.
#pragma once

#include "robot/localisation.hpp"

namespace laylearn {

class PoseFilter {
 public:
  explicit PoseFilter(double time_constant_s = 0.3) : tau_(time_constant_s) {}
  // Folds in one estimate taken dt seconds after the previous one; the first is taken as is.
  const Pose2D& update(const Pose2D& estimate, double dt);
  const Pose2D& pose() const { return pose_; }
  bool started() const { return started_; }
  void reset() { started_ = false; }

 private:
  double tau_;
  bool started_ = false;
  Pose2D pose_;
  double cos_ = 1, sin_ = 0;
};

}  // namespace laylearn
