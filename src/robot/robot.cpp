#include "robot/robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "robot/frame_recording.hpp"
#include "robot/mujoco_fk.hpp"

namespace laylearn {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// World height of a geom's lowest point (exact for spheres, capsules and boxes; the bounding
// sphere for anything else).
double lowest_point_z(const mjModel* m, const mjData* d, int g) {
  const mjtNum* size = m->geom_size + 3 * g;
  const mjtNum* r = d->geom_xmat + 9 * g;  // row 2 = world z of the geom's x, y, z axes
  const double z = d->geom_xpos[3 * g + 2];
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      return z - size[0];
    case mjGEOM_CAPSULE:
      return z - std::abs(r[8]) * size[1] - size[0];
    case mjGEOM_BOX:
      return z - std::abs(r[6]) * size[0] - std::abs(r[7]) * size[1] - std::abs(r[8]) * size[2];
    default:
      return z - m->geom_rbound[g];
  }
}

}  // namespace

JointAngles default_stance() {
  JointAngles s = zero_pose();
  for (Leg leg : kLegs) {
    const LegGeometry& g = leg_geometry(leg);
    const IkResult r = leg_ik(leg, {g.j1.x, g.side_sign * 67.2, -112.0});
    if (!r.ok()) throw std::logic_error("default stance unreachable: " + r.message);
    s[leg_joint(leg, 0)] = r.angles.rotator_deg;
    s[leg_joint(leg, 1)] = r.angles.elevator_deg;
    s[leg_joint(leg, 2)] = r.angles.knee_deg;
  }
  return s;
}

Robot::Robot(std::shared_ptr<const RobotModel> model, RobotOptions options)
    : model_(std::move(model)),
      options_(options),
      d_(mj_makeData(model_->model())),
      servos_(default_stance()) {
  if (d_ == nullptr) throw std::runtime_error("MuJoCo could not allocate simulation data");
}

Robot::~Robot() { mj_deleteData(d_); }

void Robot::reset(double x_mm, double y_mm, double heading_deg, const JointAngles& stance) {
  const mjModel* m = model_->model();
  if (model_->has_ball()) {
    const mjtNum* home = m->qpos0 + model_->ball_qpos_adr();
    reset(x_mm, y_mm, heading_deg, stance, home[0] * 1000, home[1] * 1000);
  } else {
    reset(x_mm, y_mm, heading_deg, stance, 0, 0);
  }
}

void Robot::place_ball(double x_mm, double y_mm) {
  if (!model_->has_ball()) throw std::logic_error("the scene " + model_->path() + " has no ball");
  const mjModel* m = model_->model();
  mjtNum* q = d_->qpos + model_->ball_qpos_adr();
  const double radius_m = m->geom_size[3 * m->body_geomadr[model_->ball_body()]];
  q[0] = x_mm / 1000;
  q[1] = y_mm / 1000;
  q[2] = radius_m;
  q[3] = 1;
  q[4] = q[5] = q[6] = 0;
  for (int k = 0; k < 6; ++k) d_->qvel[model_->ball_dof_adr() + k] = 0;
  mj_forward(m, d_);
}

Robot::BallState Robot::ball() const {
  if (!model_->has_ball()) throw std::logic_error("the scene " + model_->path() + " has no ball");
  const mjtNum* q = d_->qpos + model_->ball_qpos_adr();
  const mjtNum* v = d_->qvel + model_->ball_dof_adr();
  return {q[0] * 1000, q[1] * 1000, q[2] * 1000, v[0] * 1000, v[1] * 1000};
}

Vec3mm Robot::ball_in_body_mm() const {
  if (!model_->has_ball()) throw std::logic_error("the scene " + model_->path() + " has no ball");
  return world_to_body_mm(d_, model_->torso_body(), d_->xpos + 3 * model_->ball_body());
}

void Robot::reset(double x_mm, double y_mm, double heading_deg, const JointAngles& stance,
                  double ball_x_mm, double ball_y_mm) {
  const mjModel* m = model_->model();
  mj_resetData(m, d_);
  servos_.reset(stance);
  const JointAngles& pose = servos_.targets();
  for (std::size_t i = 0; i < kNumJoints; ++i)
    d_->qpos[model_->qpos_adr(joint_at(i))] = pose.deg[i] * kRad;

  // Tilt the torso so that front and hind, left and right feet are level with each other.
  std::array<Vec3mm, kNumLegs> f;
  for (Leg leg : kLegs)
    f[index(leg)] =
        leg_fk(leg, {pose[leg_joint(leg, 0)], pose[leg_joint(leg, 1)], pose[leg_joint(leg, 2)]});
  const auto avg = [&](Leg a, Leg b, double Vec3mm::*c) {
    return 0.5 * (f[index(a)].*c + f[index(b)].*c);
  };
  const double pitch =
      std::atan2(avg(Leg::LF, Leg::RF, &Vec3mm::z) - avg(Leg::LH, Leg::RH, &Vec3mm::z),
                 avg(Leg::LF, Leg::RF, &Vec3mm::x) - avg(Leg::LH, Leg::RH, &Vec3mm::x));
  const double roll =
      -std::atan2(avg(Leg::LF, Leg::LH, &Vec3mm::z) - avg(Leg::RF, Leg::RH, &Vec3mm::z),
                  avg(Leg::LF, Leg::LH, &Vec3mm::y) - avg(Leg::RF, Leg::RH, &Vec3mm::y));
  double qyaw[4], qpitch[4], qroll[4], tmp[4], q[4];
  const double z_axis[3] = {0, 0, 1}, y_axis[3] = {0, 1, 0}, x_axis[3] = {1, 0, 0};
  mju_axisAngle2Quat(qyaw, z_axis, heading_deg * kRad);
  mju_axisAngle2Quat(qpitch, y_axis, pitch);
  mju_axisAngle2Quat(qroll, x_axis, roll);
  mju_mulQuat(tmp, qyaw, qpitch);
  mju_mulQuat(q, tmp, qroll);
  mjtNum* root = d_->qpos + model_->root_qpos_adr();
  root[0] = x_mm / 1000;
  root[1] = y_mm / 1000;
  root[2] = 0;
  for (int k = 0; k < 4; ++k) root[3 + k] = q[k];
  mj_kinematics(m, d_);
  // Lower it until its lowest colliding geom (a foot, for any sensible stance) touches the floor.
  double lowest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g)
    if (model_->is_robot_geom(g) && (m->geom_contype[g] || m->geom_conaffinity[g]))
      lowest = std::min(lowest, lowest_point_z(m, d_, g));
  root[2] = -lowest;
  mj_forward(m, d_);
  if (model_->has_ball()) place_ball(ball_x_mm, ball_y_mm);

  apply_commands();
  const auto settle_frames =
      static_cast<int>(std::lround(options_.settle_s / RobotModel::kFrameSeconds));
  for (int i = 0; i < settle_frames; ++i) step_frame();
  d_->time = 0;
  frames_ = 0;
}

void Robot::set_targets_deg(const JointAngles& targets) { servos_.set_targets(targets); }
void Robot::set_target_deg(JointId j, double deg) { servos_.set_target(j, deg); }
void Robot::set_targets_deg(std::initializer_list<std::pair<JointId, double>> subset) {
  for (const auto& [j, deg] : subset) servos_.set_target(j, deg);
}
void Robot::set_leg_targets_deg(Leg leg, const LegAngles& a) {
  servos_.set_target(leg_joint(leg, 0), a.rotator_deg);
  servos_.set_target(leg_joint(leg, 1), a.elevator_deg);
  servos_.set_target(leg_joint(leg, 2), a.knee_deg);
}

void Robot::apply_commands() {
  const JointAngles& c = servos_.commands();
  for (std::size_t i = 0; i < kNumJoints; ++i)
    d_->ctrl[model_->actuator_id(joint_at(i))] = c.deg[i] * kRad;
}

void Robot::step_frame() {
  servos_.step(RobotModel::kFrameSeconds);
  apply_commands();
  const mjModel* m = model_->model();
  const mjtNum* v = d_->qvel + model_->root_dof_adr();
  velocity_before_frame_ = {v[0], v[1], v[2]};
  if (FrameRecording* r = FrameRecording::active()) r->add(m, d_);
  for (int i = 0; i < model_->frame_substeps(); ++i) mj_step(m, d_);
  velocity_after_frame_ = {v[0], v[1], v[2]};
  ++frames_;
}

std::array<double, 3> Robot::accelerometer_m_s2() const {
  const mjModel* m = model_->model();
  const mjtNum* r = d_->xmat + 9 * model_->torso_body();  // row-major: world axis i, body axis j
  double f[3];
  for (int i = 0; i < 3; ++i)
    f[i] = (velocity_after_frame_[i] - velocity_before_frame_[i]) / RobotModel::kFrameSeconds -
           m->opt.gravity[i];
  return {r[0] * f[0] + r[3] * f[1] + r[6] * f[2], r[1] * f[0] + r[4] * f[1] + r[7] * f[2],
          r[2] * f[0] + r[5] * f[1] + r[8] * f[2]};
}

double Robot::time_s() const { return d_->time; }

TorsoPose Robot::torso_pose() const {
  const int b = model_->torso_body();
  const mjtNum* p = d_->xpos + 3 * b;
  const mjtNum* r = d_->xmat + 9 * b;  // row-major: r[3*i + j] = world axis i of body axis j
  TorsoPose t;
  t.x_mm = 1000 * p[0];
  t.y_mm = 1000 * p[1];
  t.z_mm = 1000 * p[2];
  t.heading_deg = std::atan2(r[3], r[0]) / kRad;
  t.pitch_deg = std::asin(std::clamp(-r[6], -1.0, 1.0)) / kRad;
  t.roll_deg = std::atan2(r[7], r[8]) / kRad;
  t.tilt_deg = std::acos(std::clamp(r[8], -1.0, 1.0)) / kRad;
  return t;
}

TorsoVelocity Robot::torso_velocity() const {
  const mjtNum* v = d_->qvel + model_->root_dof_adr();  // linear (world), angular (body)
  const mjtNum* r = d_->xmat + 9 * model_->torso_body();
  TorsoVelocity out;
  out.vx_mm_s = 1000 * v[0];
  out.vy_mm_s = 1000 * v[1];
  out.vz_mm_s = 1000 * v[2];
  const double h = std::atan2(r[3], r[0]);
  out.forward_mm_s = out.vx_mm_s * std::cos(h) + out.vy_mm_s * std::sin(h);
  out.left_mm_s = -out.vx_mm_s * std::sin(h) + out.vy_mm_s * std::cos(h);
  // World vertical component of the body-frame angular velocity: row 2 of R times omega.
  out.yaw_rate_deg_s = (r[6] * v[3] + r[7] * v[4] + r[8] * v[5]) / kRad;
  return out;
}

JointAngles Robot::joint_positions_deg() const {
  JointAngles a;
  for (std::size_t i = 0; i < kNumJoints; ++i)
    a.deg[i] = d_->qpos[model_->qpos_adr(joint_at(i))] / kRad;
  return a;
}

double Robot::joint_position_deg(JointId j) const { return d_->qpos[model_->qpos_adr(j)] / kRad; }

bool Robot::geom_touching(int geom) const {
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    if ((c.geom1 == geom || c.geom2 == geom) && c.dist <= 0) return true;
  }
  return false;
}

bool Robot::chin_contact() const { return geom_touching(model_->chin_geom()); }

BallTouch Robot::ball_touch() const {
  BallTouch out;
  if (!model_->has_ball()) return out;
  const mjModel* m = model_->model();
  const int ball = model_->ball_body(), torso = model_->torso_body(),
            chin_body = m->geom_bodyid[model_->chin_geom()];
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    if (c.dist > 0) continue;
    int other = -1;
    if (m->geom_bodyid[c.geom1] == ball) other = c.geom2;
    if (m->geom_bodyid[c.geom2] == ball) other = c.geom1;
    if (other < 0 || !model_->is_robot_geom(other)) continue;
    const int body = m->geom_bodyid[other];
    if (body == torso) {
      out.torso = true;
    } else if (body == chin_body) {
      out.chin = true;
    } else {
      // The head chain is the head body and the links between it and the torso (neck, pan).
      bool on_head = false;
      for (int b = model_->head_body(); b > 0 && b != torso; b = m->body_parentid[b])
        on_head = on_head || b == body;
      if (on_head) {
        out.head = true;
      } else {
        out.leg = true;
      }
    }
  }
  return out;
}

std::array<bool, kNumLegs> Robot::paw_contacts() const {
  std::array<bool, kNumLegs> out{};
  for (Leg leg : kLegs) out[index(leg)] = geom_touching(model_->foot_geom(leg));
  return out;
}

bool Robot::fallen() const {
  const TorsoPose p = torso_pose();
  return p.tilt_deg > options_.fall.max_tilt_deg || p.z_mm < options_.fall.min_height_mm;
}

int Robot::warnings() const {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d_->warning[i].number;
  return n;
}

}  // namespace laylearn
