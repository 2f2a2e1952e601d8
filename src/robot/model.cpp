#include "robot/model.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "core/data_dir.hpp"
#include "core/errors.hpp"
#include "core/format.hpp"
#include "robot/contact_filter.hpp"
#include "robot/mujoco_warnings.hpp"

namespace laylearn {
namespace {

int need(const mjModel* m, mjtObj type, const std::string& name, const std::string& path,
         const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw InputError(path, name, std::string("an ERS-7 ") + what + " named '" + name + "'", "none");
  return id;
}

}  // namespace

std::string models_dir() { return (data_dir() / "models").string(); }

std::string default_scene_path() {
  return (std::filesystem::path(models_dir()) / "scene.xml").string();
}

std::string flat_scene_path() {
  return (std::filesystem::path(models_dir()) / "ers7" / "ers7_flat.xml").string();
}

std::shared_ptr<const RobotModel> RobotModel::load(const std::string& scene_path) {
  if (!std::filesystem::is_regular_file(scene_path))
    throw InputError(scene_path + ": expected an MJCF scene file, found no such file");
  install_mujoco_warning_handler();
  char error[1024] = "";
  mjModel* m = mj_loadXML(scene_path.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) throw InputError(scene_path + ": MuJoCo could not load the scene: " + error);
  // The constructor takes ownership at once so that a throw below frees the model.
  return std::shared_ptr<const RobotModel>(new RobotModel(m, scene_path));
}

RobotModel::RobotModel(mjModel* m, std::string path) : m_(m), path_(std::move(path)) {
  install_contact_filter();
  try {
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const std::string name(joint_name(joint_at(i)));
      joint_[i] = need(m_, mjOBJ_JOINT, name, path_, "joint");
      if (m_->jnt_type[joint_[i]] != mjJNT_HINGE || !m_->jnt_limited[joint_[i]])
        throw InputError(path_, name, "a limited hinge joint", "another kind of joint");
      qpos_[i] = m_->jnt_qposadr[joint_[i]];
      dof_[i] = m_->jnt_dofadr[joint_[i]];
      actuator_[i] = need(m_, mjOBJ_ACTUATOR, name, path_, "actuator");
    }
    torso_ = need(m_, mjOBJ_BODY, "torso", path_, "body");
    head_ = need(m_, mjOBJ_BODY, "head", path_, "body");
    const int root = need(m_, mjOBJ_JOINT, "root", path_, "free joint");
    if (m_->jnt_type[root] != mjJNT_FREE || m_->jnt_bodyid[root] != torso_)
      throw InputError(path_, "root", "the torso's free joint", "another joint");
    root_qpos_ = m_->jnt_qposadr[root];
    root_dof_ = m_->jnt_dofadr[root];
    for (Leg leg : kLegs)
      foot_[index(leg)] = need(m_, mjOBJ_GEOM, std::string(leg_name(leg)) + "_foot", path_, "geom");
    chin_ = need(m_, mjOBJ_GEOM, "chin", path_, "geom");
    camera_site_ = need(m_, mjOBJ_SITE, "camera", path_, "site");
    camera_ = need(m_, mjOBJ_CAMERA, "head_camera", path_, "camera");
    ball_body_ = mj_name2id(m_, mjOBJ_BODY, "ball");
    if (ball_body_ >= 0) {
      const int j = mj_name2id(m_, mjOBJ_JOINT, "ball_root");
      if (j < 0 || m_->jnt_type[j] != mjJNT_FREE || m_->jnt_bodyid[j] != ball_body_)
        throw InputError(path_ + ": expected the body 'ball' to have a free joint 'ball_root', found none");
      ball_qpos_ = m_->jnt_qposadr[j];
      ball_dof_ = m_->jnt_dofadr[j];
    }
    const double steps = kFrameSeconds / m_->opt.timestep;
    substeps_ = static_cast<int>(std::lround(steps));
    if (substeps_ < 1 || std::abs(steps - substeps_) > 1e-9)
      throw InputError(path_, "option.timestep", "a timestep dividing the 8 ms servo frame",
                       fmt_num(m_->opt.timestep) + " s");
  } catch (...) {
    mj_deleteModel(m_);
    throw;
  }
}

RobotModel::~RobotModel() { mj_deleteModel(m_); }

bool RobotModel::is_robot_geom(int geom) const {
  return geom >= 0 && geom < m_->ngeom && m_->body_rootid[m_->geom_bodyid[geom]] == torso_;
}

double RobotModel::total_mass_kg() const {
  double sum = 0;
  for (int b = 0; b < m_->nbody; ++b)
    if (m_->body_rootid[b] == torso_) sum += m_->body_mass[b];
  return sum;
}

}  // namespace laylearn
