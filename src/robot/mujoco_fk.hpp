// Forward kinematics by MuJoCo's own mj_kinematics on the loaded model: what is simulated, not a
// separate formula. Results in the body frame (the torso's frame), millimetres.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>

#include "robot/kinematics.hpp"
#include "robot/model.hpp"

namespace laylearn {

struct BodyFrameFk {
  std::array<Vec3mm, kNumLegs> feet_mm;  // foot-ball centres, by Leg
  Vec3mm camera_mm;                      // the camera site (optical centre)
  Vec3mm camera_axis;                    // unit optical axis (the site's x) in the body frame
  Vec3mm chin_mm;                        // centre of the chin geom
};

// A world point expressed in the torso's frame of `d` (mm); world in metres.
Vec3mm world_to_body_mm(const mjData* d, int torso_body, const mjtNum* world_m);

// Owns a scratch mjData: one per thread.
class MujocoFk {
 public:
  explicit MujocoFk(std::shared_ptr<const RobotModel> model);
  ~MujocoFk();
  MujocoFk(const MujocoFk&) = delete;
  MujocoFk& operator=(const MujocoFk&) = delete;

  // Angles are not range-checked here: kinematics is defined beyond the limits.
  BodyFrameFk compute(const JointAngles& angles);

 private:
  std::shared_ptr<const RobotModel> model_;
  mjData* d_;
};

}  // namespace laylearn
