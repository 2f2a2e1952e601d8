#include "robot/turn_motion.hpp"

#include <cmath>

#include "robot/localisation.hpp"
#include "robot/robot.hpp"

namespace laylearn {

TurnMotion::TurnMotion(const GaitParams& gait, double angle_deg, double sign, TurnSettings settings)
    : engine_(gait), angle_deg_(angle_deg), sign_(sign >= 0 ? 1.0 : -1.0), settings_(settings) {}

void TurnMotion::start(const Robot& robot) {
  engine_ = WalkEngine(engine_.gait());
  last_yaw_deg_ = body_yaw_deg(robot.data(), robot.robot_model().torso_body());
  turned_deg_ = t_ = 0;
  stopping_ = done_ = false;
  engine_.command({0.0, sign_ * settings_.turn_command, 0.0});
}

bool TurnMotion::step(Robot& robot) {
  if (done_) return true;
  const double yaw = body_yaw_deg(robot.data(), robot.robot_model().torso_body());
  turned_deg_ += wrap_deg(yaw - last_yaw_deg_);
  last_yaw_deg_ = yaw;
  t_ += RobotModel::kFrameSeconds;
  if (!stopping_ &&
      (sign_ * turned_deg_ >= angle_deg_ - settings_.stop_lead_deg || t_ >= settings_.timeout_s)) {
    engine_.stop();
    stopping_ = true;
  }
  if (stopping_ && engine_.stopped()) {
    done_ = true;
    return true;
  }
  engine_.step(robot);
  return false;
}

}  // namespace laylearn
