#include "robot/ball_search.hpp"

#include "robot/robot.hpp"

namespace laylearn {

bool BallSearch::step(Robot& robot, WalkEngine& engine, HeadTracker& head,
                      const BallPercept& percept, const HeadAngles& measured) {
  const HeadAngles h = head.update(percept, measured, RobotModel::kFrameSeconds);
  robot.set_targets_deg({{JointId::neck_tilt, h.tilt_deg},
                         {JointId::neck_pan, h.pan_deg},
                         {JointId::head_nod, h.nod_deg}});
  if (percept.valid) return true;
  engine.command({0.0, sign_ * settings_.turn_command, 0.0});
  return false;
}

}  // namespace laylearn
