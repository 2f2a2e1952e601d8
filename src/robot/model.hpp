// The loaded robot scene: one read-only mjModel shared by every Robot simulating in it.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

#include "robot/joints.hpp"

namespace laylearn {

// Paths under <data dir>/models (core/data_dir.hpp: $LAYLEARN_DATA_DIR, else an installed
// prefix's share/laylearn, else the source tree the program was built from).
std::string default_scene_path();  // models/scene.xml: the 2004 field, the ball and one ERS-7
std::string flat_scene_path();     // models/ers7/ers7_flat.xml: the robot alone on a carpet plane
// The models/ directory those paths are resolved in.
std::string models_dir();

class RobotModel {
 public:
  // Loads and compiles an MJCF scene that includes models/ers7/ers7.xml. A missing file, an MJCF
  // error or a scene without the ERS-7's named elements is an InputError quoting MuJoCo.
  static std::shared_ptr<const RobotModel> load(const std::string& scene_path);
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const mjModel* model() const { return m_; }
  const std::string& path() const { return path_; }

  int joint_id(JointId j) const { return joint_[index(j)]; }
  int qpos_adr(JointId j) const { return qpos_[index(j)]; }
  int dof_adr(JointId j) const { return dof_[index(j)]; }
  int actuator_id(JointId j) const { return actuator_[index(j)]; }
  int torso_body() const { return torso_; }
  int head_body() const { return head_; }
  int root_qpos_adr() const { return root_qpos_; }
  int root_dof_adr() const { return root_dof_; }
  int foot_geom(Leg leg) const { return foot_[index(leg)]; }
  int chin_geom() const { return chin_; }
  int camera_site() const { return camera_site_; }
  int camera_id() const { return camera_; }
  // The ball (body `ball` with free joint `ball_root`), if the scene has one; -1 otherwise.
  bool has_ball() const { return ball_body_ >= 0; }
  int ball_body() const { return ball_body_; }
  int ball_qpos_adr() const { return ball_qpos_; }
  int ball_dof_adr() const { return ball_dof_; }
  // True for geoms on the robot (the torso's subtree).
  bool is_robot_geom(int geom) const;
  double total_mass_kg() const;                     // the robot's bodies only
  int frame_substeps() const { return substeps_; }  // physics steps per 8 ms servo frame

  static constexpr double kFrameSeconds = 0.008;

 private:
  RobotModel(mjModel* m, std::string path);
  mjModel* m_;
  std::string path_;
  std::array<int, kNumJoints> joint_{}, qpos_{}, dof_{}, actuator_{};
  std::array<int, kNumLegs> foot_{};
  int torso_ = -1, head_ = -1, root_qpos_ = -1, root_dof_ = -1, chin_ = -1, camera_site_ = -1,
      camera_ = -1, substeps_ = 0, ball_body_ = -1, ball_qpos_ = -1, ball_dof_ = -1;
};

}  // namespace laylearn
