// The side kick of ball acquisition (Fig. 4 lines 13-16): a captured ball, held between the chin
// and the chest, is swept out toward whichever side of the robot the field centre lies, so the
// next trial starts in the open field. The head swings hard to that side (the pan joint is the
// ERS-7's fastest, 10 rad/s) with the chin kept low, which drives the ball out sideways; then
// the head comes back up and the legs return to the crouch they kicked from.
#pragma once

#include "robot/joints.hpp"
#include "robot/localisation.hpp"

namespace laylearn {

class Robot;

struct KickSettings {
  double tilt_deg = -60;  // chin a little off the chest during the sweep, below the ball's top
  double nod_deg = 15;
  double pan_deg = 88;     // the pan limit, toward the kick side
  double lift_s = 0.05;    // the chin eases off the ball before the sweep
  double sweep_s = 0.35;   // the pan's swing to the side and its hold
  double recover_s = 0.4;  // the head comes back to look ahead and down
  double recover_tilt_deg = -30;
};

class KickMotion {
 public:
  explicit KickMotion(KickSettings settings = {}) : settings_(settings) {}

  // Starts a kick toward `side` (of the robot, seen along its heading) from the current targets.
  void start(const Robot& robot, Side side);
  // One 8 ms frame: sets the head targets (legs hold). True once the kick is over.
  bool step(Robot& robot);
  bool done() const { return done_; }
  Side side() const { return side_; }

 private:
  KickSettings settings_;
  Side side_ = Side::left;
  double t_ = 0;
  bool done_ = false;
};

}  // namespace laylearn
