// The camera rig scene (tests/robot/data/camera_rig.xml) with helpers to pose it.
#pragma once

#include <array>
#include <cmath>

#include "perception_test_support.hpp"
#include "robot/perception.hpp"

namespace laylearn::test {

struct RigScene {
  ModelPtr m = load_model("tests/robot/data/camera_rig.xml");
  DataPtr d{mj_makeData(m.get())};
  CameraRig rig = find_camera_rig(m.get());
  int ball = mj_name2id(m.get(), mjOBJ_BODY, "ball");
  int tilt = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "rig_tilt")];
  int pan = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "rig_pan")];
  int nod = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "rig_nod")];
  int mocap = m->body_mocapid[rig.torso_body_id];

  // Torso origin at (x, y, z) m, heading yaw_deg; head joints in degrees.
  void pose(double x, double y, double z, double yaw_deg, double tilt_deg = 0, double pan_deg = 0,
            double nod_deg = 0) {
    d->mocap_pos[3 * mocap] = x;
    d->mocap_pos[3 * mocap + 1] = y;
    d->mocap_pos[3 * mocap + 2] = z;
    d->mocap_quat[4 * mocap] = std::cos(0.5 * yaw_deg / kDeg);
    d->mocap_quat[4 * mocap + 1] = 0;
    d->mocap_quat[4 * mocap + 2] = 0;
    d->mocap_quat[4 * mocap + 3] = std::sin(0.5 * yaw_deg / kDeg);
    head(tilt_deg, pan_deg, nod_deg);
  }
  void head(double tilt_deg, double pan_deg, double nod_deg) {
    d->qpos[tilt] = tilt_deg / kDeg;
    d->qpos[pan] = pan_deg / kDeg;
    d->qpos[nod] = nod_deg / kDeg;
    mj_forward(m.get(), d.get());
  }
  void ball_at(double x, double y, double z = 0.042) {
    place_ball(m.get(), d.get(), x, y, z);
    mj_forward(m.get(), d.get());
  }
  // The ball centre in the camera frame (m).
  std::array<double, 3> ball_in_camera() const {
    const mjtNum* c = d->site_xpos + 3 * rig.site_id;
    const mjtNum* R = d->site_xmat + 9 * rig.site_id;
    const mjtNum* b = d->xpos + 3 * ball;
    const double v[3] = {b[0] - c[0], b[1] - c[1], b[2] - c[2]};
    return {R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
            R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
  }
  // Points the camera at the ball with pan and nod (tilt left as it is).
  void look_at_ball() {
    for (int i = 0; i < 20; ++i) {
      const auto p = ball_in_camera();
      d->qpos[pan] += std::atan2(p[1], p[0]);
      d->qpos[nod] += std::atan2(p[2], std::hypot(p[0], p[1]));
      mj_forward(m.get(), d.get());
    }
  }
  // The world position of the body-frame point (x, y) mm on the torso's ground plane.
  std::array<double, 2> body_point(double x_mm, double y_mm) const {
    const mjtNum* t = d->xpos + 3 * rig.torso_body_id;
    const mjtNum* R = d->xmat + 9 * rig.torso_body_id;
    return {t[0] + (R[0] * x_mm + R[1] * y_mm) / 1000, t[1] + (R[3] * x_mm + R[4] * y_mm) / 1000};
  }
};

}  // namespace laylearn::test
