// Which parts of the robot the ball touches (Robot::ball_touch): ground truth the ERS-7 has no
// sensor for, used to tell the chin trap (the ball pressed against the chest) from a head that
// rests on a ball further out (docs/acquisition.md).
#pragma once

namespace laylearn {

struct BallTouch {
  bool torso = false;  // the chest and belly
  bool head = false;   // skull, muzzle, neck
  bool chin = false;   // the lower jaw
  bool leg = false;
};

}  // namespace laylearn
