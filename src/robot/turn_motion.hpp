// Turning in place by a given angle on the walk engine (Fig. 4 line 19: "turn 180 deg in place",
// which knocks a ball that is still close away). The angle turned is measured by odometry: the
// change of the torso's yaw, which the real robot dead-reckons from its legs and which is far
// better than a single beacon fix over half a turn.
#pragma once

#include "robot/walk_engine.hpp"

namespace laylearn {

class Robot;

struct TurnSettings {
  double turn_command = 1.0;  // fraction of the gait's full turning stroke
  // The walk decelerates after stop() (its commands ramp), so the stop is asked for this much
  // before the angle is reached; what is left over is the turn's error.
  double stop_lead_deg = 10;
  double timeout_s = 15;  // a gait that cannot turn gives up
};

class TurnMotion {
 public:
  // sign: +1 turns left (counter-clockwise), -1 right.
  TurnMotion(const GaitParams& gait, double angle_deg, double sign, TurnSettings settings = {});

  void start(const Robot& robot);
  // One 8 ms frame (sets the leg targets; call before robot.step_frame()). True once the walk
  // has come to a stand after the turn.
  bool step(Robot& robot);
  bool done() const { return done_; }
  double turned_deg() const { return turned_deg_; }  // signed, + left

 private:
  WalkEngine engine_;
  double angle_deg_, sign_;
  TurnSettings settings_;
  double last_yaw_deg_ = 0, turned_deg_ = 0, t_ = 0;
  bool stopping_ = false, done_ = false;
};

}  // namespace laylearn
