// Shared fixtures of the field and perception tests: MuJoCo models loaded from the repository.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

namespace laylearn::test {

inline constexpr double kDeg = 180.0 / std::numbers::pi;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline ModelPtr load_model(const std::string& relative_path) {
  const std::string path = std::string(LAYLEARN_SOURCE_DIR) + "/" + relative_path;
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << path << ": " << error;
  return ModelPtr(m);
}

inline int id_of(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  EXPECT_GE(id, 0) << "no object named " << name;
  return id;
}

// Places the ball's free joint at a world position, at rest.
inline void place_ball(const mjModel* m, mjData* d, double x, double y, double z) {
  const int j = mj_name2id(m, mjOBJ_JOINT, "ball_root");
  const int q = m->jnt_qposadr[j], v = m->jnt_dofadr[j];
  d->qpos[q] = x;
  d->qpos[q + 1] = y;
  d->qpos[q + 2] = z;
  d->qpos[q + 3] = 1;
  d->qpos[q + 4] = d->qpos[q + 5] = d->qpos[q + 6] = 0;
  for (int i = 0; i < 6; ++i) d->qvel[v + i] = 0;
}

}  // namespace laylearn::test
