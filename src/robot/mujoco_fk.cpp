#include "robot/mujoco_fk.hpp"

#include <numbers>

namespace laylearn {

Vec3mm world_to_body_mm(const mjData* d, int torso_body, const mjtNum* world_m) {
  const mjtNum* p = d->xpos + 3 * torso_body;
  const mjtNum* r = d->xmat + 9 * torso_body;  // row-major body->world rotation
  const mjtNum v[3] = {world_m[0] - p[0], world_m[1] - p[1], world_m[2] - p[2]};
  // Body coordinates are R^T v.
  return {1000 * (r[0] * v[0] + r[3] * v[1] + r[6] * v[2]),
          1000 * (r[1] * v[0] + r[4] * v[1] + r[7] * v[2]),
          1000 * (r[2] * v[0] + r[5] * v[1] + r[8] * v[2])};
}

MujocoFk::MujocoFk(std::shared_ptr<const RobotModel> model)
    : model_(std::move(model)), d_(mj_makeData(model_->model())) {}

MujocoFk::~MujocoFk() { mj_deleteData(d_); }

BodyFrameFk MujocoFk::compute(const JointAngles& angles) {
  const mjModel* m = model_->model();
  mj_resetData(m, d_);
  for (std::size_t i = 0; i < kNumJoints; ++i)
    d_->qpos[model_->qpos_adr(joint_at(i))] = angles.deg[i] * std::numbers::pi / 180.0;
  mj_kinematics(m, d_);
  const int torso = model_->torso_body();
  BodyFrameFk out;
  for (Leg leg : kLegs)
    out.feet_mm[index(leg)] =
        world_to_body_mm(d_, torso, d_->geom_xpos + 3 * model_->foot_geom(leg));
  const int site = model_->camera_site();
  out.camera_mm = world_to_body_mm(d_, torso, d_->site_xpos + 3 * site);
  const mjtNum* sm = d_->site_xmat + 9 * site;  // column 0 is the site's x axis in the world
  const mjtNum tip[3] = {d_->site_xpos[3 * site] + sm[0], d_->site_xpos[3 * site + 1] + sm[3],
                         d_->site_xpos[3 * site + 2] + sm[6]};
  const Vec3mm t = world_to_body_mm(d_, torso, tip);
  out.camera_axis = {(t.x - out.camera_mm.x) / 1000, (t.y - out.camera_mm.y) / 1000,
                     (t.z - out.camera_mm.z) / 1000};
  out.chin_mm = world_to_body_mm(d_, torso, d_->geom_xpos + 3 * model_->chin_geom());
  return out;
}

}  // namespace laylearn
