// Looking for the ball (Fig. 4 line 3, "locate ball"): turn in place on the walk engine while the
// head tracker sweeps its scan rows, until the camera sees the ball.
#pragma once

#include "robot/head_tracker.hpp"
#include "robot/walk_engine.hpp"

namespace laylearn {

class Robot;

struct SearchSettings {
  double turn_command = 0.6;  // fraction of the full turning stroke: slow enough for the camera
};

class BallSearch {
 public:
  explicit BallSearch(SearchSettings settings = {}) : settings_(settings) {}

  // sign: the side to turn to (+1 left), normally the side the ball was last seen on.
  void start(double sign) { sign_ = sign >= 0 ? 1.0 : -1.0; }
  // One 8 ms frame: points the head where the tracker's scan is and, while the ball is not found,
  // commands the walk to turn (the caller steps the engine). Returns true once the percept is
  // valid again (the search is over).
  bool step(Robot& robot, WalkEngine& engine, HeadTracker& head, const BallPercept& percept,
            const HeadAngles& measured);
  double sign() const { return sign_; }

 private:
  SearchSettings settings_;
  double sign_ = 1;
};

}  // namespace laylearn
