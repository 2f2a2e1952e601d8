// Pictures of a simulated robot in its scene: MuJoCo's own renderer drawing off screen on Mesa's
// software OpenGL (OSMesa), so it needs neither a display nor a GPU. Used by the Python package's
// Robot.render() and Ers7Joints-v0's render_mode="rgb_array" (docs/python.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace laylearn {

class Robot;
class RobotModel;

// Where the picture is taken from.
struct RenderView {
  enum class Kind {
    follow,  // a free camera looking at the torso from behind and above, turning with the robot
    head,    // the robot's own camera (models/ers7/ers7.xml head_camera, fovy 45.2 deg)
  };
  Kind kind = Kind::follow;
  // follow only: the camera's distance from the torso, the direction it stands in relative to
  // the robot's heading (180 = straight behind, 90 = on the robot's left, 150 = behind and to
  // the left) and its elevation (negative = looking down from above).
  double distance_m = 0.9;
  double azimuth_deg = 150;
  double elevation_deg = -25;
};

// "follow" or "head"; anything else is an InputError naming `key`.
RenderView::Kind render_view_kind(const std::string& name, const std::string& key);

// An OpenGL context of its own and MuJoCo's rendering state for one model, drawing pictures of
// width x height pixels (at most the model's <visual><global offwidth/offheight>, 640 x 480 when
// the model does not say). Rendering reads the robot's state and changes nothing in it: a
// trajectory is the same whether it is rendered or not. Not thread-safe: one renderer, one thread
// at a time (it makes its own context current on the calling thread).
class SceneRenderer {
 public:
  // An InputError for a size outside 1..the offscreen buffer; a std::runtime_error when Mesa
  // cannot make a context.
  SceneRenderer(const RobotModel& model, int width, int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  int width() const;
  int height() const;
  // The robot (which must simulate in this renderer's model) seen from `view`: width x height x 3
  // bytes of RGB, the top row first.
  std::vector<std::uint8_t> render(Robot& robot, const RenderView& view);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace laylearn
