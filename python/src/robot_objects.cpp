#include "robot_objects.hpp"

#include <cmath>

namespace laylearn::python {

JointAngles angles_arg(const py::handle& v, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  if (!a || a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(kNumJoints)) {
    throw py::value_error(std::string(what) + ": 16 joint angles in degrees, in the order of "
                          "laylearn.robot.JOINTS");
  }
  JointAngles j;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    j.deg[i] = a.at(static_cast<py::ssize_t>(i));
    if (!std::isfinite(j.deg[i])) throw py::value_error(std::string(what) + ": a non-finite angle");
  }
  return j;
}

Array angles_array(const JointAngles& j) {
  Array out(static_cast<py::ssize_t>(kNumJoints));
  for (std::size_t i = 0; i < kNumJoints; ++i) out.mutable_at(static_cast<py::ssize_t>(i)) = j.deg[i];
  return out;
}

std::string scene_path(const std::string& scene) {
  if (scene == "field") return default_scene_path();
  if (scene == "flat") return flat_scene_path();
  return scene;
}

}  // namespace laylearn::python
