// The capture motion of ball acquisition and its sensing (Fidelman & Stone, Fig. 4 lines 10-11):
// stop walking and bring the chin down over the ball, commanding the head all the way to
// chin-on-chest; after a settle time, read the head-tilt joint's position sensor. A ball under
// the chin stops the soft, force-limited tilt servo short of its target; with nothing there it
// reaches the commanded -75 deg (docs/acquisition.md).
#pragma once

#include "robot/gait_params.hpp"
#include "robot/joints.hpp"
#include "robot/walk_engine.hpp"

namespace laylearn {

class Robot;

// Every number here is a task setting (task.capture in an acquisition config) with its reason in
// docs/acquisition.md, "The motions".
struct CaptureSettings {
  // The crouch (off by default): the legs take the gait's own foot positions with the foot-ball
  // centres this far below J1, the front lowered so that the chin reaches lower. Without it (the
  // paper's motion: only the head is lowered) the legs stop in the gait's stance, and the chin at
  // its lowest reaches the top of a ball in front of the chest for a front up to about 125 mm
  // (docs/acquisition.md, "The motions"; why the crouch is off: docs/results/acquisition.md).
  bool crouch = false;
  double front_foot_drop_mm = 90;
  double hind_foot_drop_mm = 105;
  // The walk carries on this long while the head starts down (the robot does not stop dead:
  // the chin comes down over a ball it is still walking onto), then the legs move from where
  // they are to the gait's stance (or the crouch) over lower_s.
  double walk_on_s = 0.2;
  double lower_s = 0.2;
  // The head is commanded down this long after the motion starts (until then it holds the
  // tracker's last targets). 0: at once, so that it is down before the crouch ends.
  double head_delay_s = 0;
  double tilt_command_deg = -75;  // chin to chest: the tilt joint's lower limit
  // With the tilt at -75 the nod places the chin: at 0 its centre comes down 6 mm in front of the
  // top of a ball held against the chest slope, so its push drives the ball into the chest.
  double nod_command_deg = 0;
  // Sensing: after settle_s from the start of the motion the tilt has either reached the command
  // (no ball) or stalled on the ball. The tilt above this threshold (2 deg short of the command,
  // outside the no-ball scatter) means the motor stopped before getting to the requested
  // position, the paper's rule.
  double settle_s = 0.8;  // from the start of the motion: walk_on_s + lower_s + 0.4 s
  double captured_above_tilt_deg = -73;
};

// The crouch of the capture: the gait's own foot positions (its locus centres) with the feet at
// the capture's drops below J1; `others` supplies the head and mouth.
JointAngles capture_crouch(const GaitParams& gait, const CaptureSettings& s,
                           const JointAngles& others);

class CaptureMotion {
 public:
  CaptureMotion(const GaitParams& gait, CaptureSettings settings = {});

  // Begins from the robot's current targets. `walk`, if given, is the walk the robot is on: it is
  // stepped for walk_on_s before the legs take the crouch (it must outlive the motion).
  void start(const Robot& robot, WalkEngine* walk = nullptr);
  // One 8 ms frame: sets the robot's targets (call before robot.step_frame()). Returns true
  // once the sensing time has passed; captured() is then the sensor's verdict.
  bool step(Robot& robot);
  bool done() const { return done_; }
  // The legs are in the crouch and the head is on its way down or stalled: the sensor is read
  // when this phase ends.
  bool sensing() const {
    return t_ >= (walk_ != nullptr ? settings_.walk_on_s : 0.0) + settings_.lower_s;
  }
  bool captured() const { return captured_; }
  double sensed_tilt_deg() const { return sensed_tilt_deg_; }
  const CaptureSettings& settings() const { return settings_; }

 private:
  GaitParams gait_;
  CaptureSettings settings_;
  WalkEngine* walk_ = nullptr;
  JointAngles from_{}, crouch_{};
  double hold_tilt_deg_ = 0, hold_nod_deg_ = 0, hold_pan_deg_ = 0;  // the head before head_delay_s
  bool lowering_ = false;
  double t_ = 0;
  bool done_ = false, captured_ = false;
  double sensed_tilt_deg_ = 0;
};

}  // namespace laylearn
