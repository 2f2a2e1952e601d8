// The simulated robot's Python objects (python/src/robot.cpp binds them; joints_env.cpp steps
// them for Ers7Joints-v0) and the argument conversions both use (robot_objects.cpp).
#pragma once

#include <pybind11/numpy.h>

#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "core/rng.hpp"
#include "robot/model.hpp"
#include "robot/perception.hpp"
#include "robot/perception_config.hpp"
#include "robot/robot.hpp"
#include "robot/scene_render.hpp"

namespace laylearn::python {

using Array = py::array_t<double>;

std::string scene_path(const std::string& scene);  // "field", "flat" or an MJCF path
// 16 joint angles (deg, JOINTS order) from a sequence, or a ValueError naming `what`.
JointAngles angles_arg(const py::handle& v, const char* what);
Array angles_array(const JointAngles& j);

// A robot in its scene, owning the model it was loaded from, and the renderer of its pictures
// once one is asked for (kept while the size stays).
class PyRobot {
 public:
  explicit PyRobot(const std::string& scene)
      : robot_(std::make_unique<Robot>(RobotModel::load(scene_path(scene)))) {}
  Robot& robot() { return *robot_; }
  const Robot& robot() const { return *robot_; }

  py::array_t<std::uint8_t> render(int width, int height, const RenderView& view) {
    if (!renderer_ || renderer_->width() != width || renderer_->height() != height) {
      renderer_.reset();
      renderer_ = std::make_unique<SceneRenderer>(robot_->robot_model(), width, height);
    }
    py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width),
                                   py::ssize_t{3}});
    std::vector<std::uint8_t> rgb;
    {
      py::gil_scoped_release release;
      rgb = renderer_->render(*robot_, view);
    }
    std::copy(rgb.begin(), rgb.end(), out.mutable_data());
    return out;
  }

 private:
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<SceneRenderer> renderer_;
};

// The camera's ball detector on one robot, with its own noise stream. Its C++ methods touch no
// Python object, so they may run with the GIL released.
class PyCamera {
 public:
  PyCamera(py::object robot, const PerceptionConfig& config, std::uint64_t seed)
      : owner_(std::move(robot)),
        robot_(&owner_.cast<PyRobot&>().robot()),
        rng_(std::make_unique<Rng>(Seed(seed))) {
    if (!robot_->robot_model().has_ball()) throw py::value_error("the camera needs a scene with a ball");
    perception_ = std::make_unique<BallPerception>(*robot_, config.camera, config.ball, *rng_);
  }
  // A camera frame's percept, remembered as the last one.
  const BallPercept& observe_now() {
    last_ = perception_->observe(robot());
    return last_;
  }
  const BallPercept& last() const { return last_; }
  Robot& robot() const { return *robot_; }
  py::dict observe() {
    const BallPercept& p = observe_now();
    py::dict d;
    d["time_s"] = p.time_s;
    d["seen"] = p.seen;
    d["valid"] = p.valid;
    d["frames_since_seen"] = p.frames_since_seen;
    d["angle_deg"] = p.ball.angle_deg;
    d["distance_mm"] = p.ball.distance_mm;
    d["image_azimuth_deg"] = p.image_azimuth_deg;
    d["image_elevation_deg"] = p.image_elevation_deg;
    d["diameter_px"] = p.diameter_px;
    d["at_image_edge"] = p.at_image_edge;
    return d;
  }
  bool due() const { return perception_->due(robot_->time_s()); }
  py::dict true_ball() const {
    const BallPolar b = perception_->true_ball(*robot_);
    py::dict d;
    d["angle_deg"] = b.angle_deg;
    d["distance_mm"] = b.distance_mm;
    return d;
  }
  std::string visibility() const {
    switch (perception_->visibility(*robot_)) {
      case Visibility::visible: return "visible";
      case Visibility::behind: return "behind";
      case Visibility::outside_fov: return "outside_fov";
      case Visibility::too_far: return "too_far";
      case Visibility::occluded: return "occluded";
      case Visibility::missed: return "missed";
    }
    return "?";
  }
  void reset() { perception_->reset(); }

 private:
  py::object owner_;  // keeps the robot alive
  Robot* robot_;      // owner_'s
  std::unique_ptr<Rng> rng_;
  std::unique_ptr<BallPerception> perception_;
  BallPercept last_;
};

}  // namespace laylearn::python
