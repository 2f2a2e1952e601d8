// One simulated ERS-7: its own mjData over a shared read-only RobotModel, servo targets in
// degrees, a control step of one 8 ms frame, and queries in mm / deg.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <utility>

#include "robot/ball_touch.hpp"
#include "robot/joints.hpp"
#include "robot/kinematics.hpp"
#include "robot/model.hpp"
#include "robot/servo.hpp"

namespace laylearn {

// Torso (body-frame origin) in the world. Angles are intrinsic Z-Y-X Euler angles, right-handed
// about the body axes: heading about z (+ = turned left), pitch about y (+ = nose down), roll
// about x (+ = left side up).
struct TorsoPose {
  double x_mm = 0, y_mm = 0, z_mm = 0;
  double heading_deg = 0, pitch_deg = 0, roll_deg = 0;
  double tilt_deg = 0;  // angle between the torso's z axis and the world's vertical
};

struct TorsoVelocity {
  double vx_mm_s = 0, vy_mm_s = 0, vz_mm_s = 0;  // world frame
  double forward_mm_s = 0, left_mm_s = 0;        // along the heading and to its left
  double yaw_rate_deg_s = 0;                     // about the world vertical
};

// fallen(): the torso tilted past max_tilt_deg from upright, or its origin (J1 height) below
// min_height_mm above the floor (the torso lies on the ground).
struct FallCriterion {
  double max_tilt_deg = 50;
  double min_height_mm = 60;
};

struct RobotOptions {
  double settle_s = 0.3;  // reset() lets the placed robot settle this long with servos holding
  FallCriterion fall;
};

// A level stance with the feet under the shoulders, body-frame origin about 125 mm above the
// floor, head looking ahead and mouth closed (docs/robot-model.md).
JointAngles default_stance();

class Robot {
 public:
  explicit Robot(std::shared_ptr<const RobotModel> model, RobotOptions options = {});
  ~Robot();
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  // Resets the whole scene's state, then stands the robot at (x, y) facing heading with its
  // joints at `stance` (clamped to limits): the torso is tilted so all four feet meet the floor
  // (z = 0) and lowered onto it, then it settles for options.settle_s with the servos holding
  // the stance. Afterwards time_s() is 0 and the targets are the stance.
  void reset(double x_mm, double y_mm, double heading_deg, const JointAngles& stance);
  // The same, with the scene's ball (if it has one) placed at rest at (ball_x, ball_y) before
  // the robot settles, so robot and ball never start inside each other.
  void reset(double x_mm, double y_mm, double heading_deg, const JointAngles& stance,
             double ball_x_mm, double ball_y_mm);

  // The ball, for scenes that have one (RobotModel::has_ball()); std::logic_error otherwise.
  // place_ball puts it at rest on the floor at (x, y).
  void place_ball(double x_mm, double y_mm);
  struct BallState {
    double x_mm = 0, y_mm = 0, z_mm = 0, vx_mm_s = 0, vy_mm_s = 0;
  };
  BallState ball() const;
  // The ball's centre in the body frame (mm).
  Vec3mm ball_in_body_mm() const;

  void set_targets_deg(const JointAngles& targets);
  void set_target_deg(JointId j, double deg);
  // A subset: {{JointId::neck_tilt, -60}, {JointId::head_nod, 15}}; the other targets stay.
  void set_targets_deg(std::initializer_list<std::pair<JointId, double>> subset);
  void set_leg_targets_deg(Leg leg, const LegAngles& a);
  // One 8 ms control frame: servo commands advance (velocity-limited), then physics steps.
  void step_frame();

  double time_s() const;
  std::uint64_t frames() const { return frames_; }
  TorsoPose torso_pose() const;
  TorsoVelocity torso_velocity() const;
  JointAngles joint_positions_deg() const;
  double joint_position_deg(JointId j) const;
  double head_tilt_deg() const { return joint_position_deg(JointId::neck_tilt); }
  // Contact of the chin geom / a foot ball with anything (a chin or paw switch pressed).
  bool chin_contact() const;
  std::array<bool, kNumLegs> paw_contacts() const;
  // Which parts of the robot the ball touches now (robot/ball_touch.hpp); all false without a
  // ball.
  BallTouch ball_touch() const;
  bool fallen() const;
  // The ERS-7's 3-axis accelerometer in the torso: the specific force (acceleration minus
  // gravity, m/s^2) in the body frame, averaged over the last 8 ms frame (the sensor is read
  // once a frame): the change of the torso's velocity over the frame less gravity. At rest it
  // reads (0, 0, +9.81) on a level body. Noise is the reader's to add (robot/ground_pose.hpp).
  std::array<double, 3> accelerometer_m_s2() const;
  // MuJoCo warnings raised since the last reset (including its settling).
  int warnings() const;

  const ServoBank& servos() const { return servos_; }
  const RobotModel& robot_model() const { return *model_; }
  const mjModel* model() const { return model_->model(); }
  mjData* data() { return d_; }
  const mjData* data() const { return d_; }
  const RobotOptions& options() const { return options_; }

 private:
  void apply_commands();
  bool geom_touching(int geom) const;

  std::shared_ptr<const RobotModel> model_;
  RobotOptions options_;
  mjData* d_;
  ServoBank servos_;
  std::uint64_t frames_ = 0;
  double time_offset_s_ = 0;
  std::array<double, 3> velocity_before_frame_{};  // the torso's world velocity (m/s)
  std::array<double, 3> velocity_after_frame_{};
};

}  // namespace laylearn
