// The simulated ERS-7 from Python (src/robot/): the scene, 8 ms frames with joint targets, the
// joints, the torso, the ball, the camera's ball percept and the walk engine.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "convert.hpp"
#include "robot_objects.hpp"
#include "core/rng.hpp"
#include "robot/gait_file.hpp"
#include "robot/gait_params.hpp"
#include "robot/joints.hpp"
#include "robot/model.hpp"
#include "robot/perception.hpp"
#include "robot/perception_config.hpp"
#include "robot/robot.hpp"
#include "robot/scene_render.hpp"
#include "robot/walk_engine.hpp"
#include "tasks/acquisition_behaviour.hpp"
#include "tasks/acquisition_policy.hpp"

namespace laylearn::python {
namespace {

JointId joint(std::size_t i) { return static_cast<JointId>(static_cast<int>(i)); }

GaitParams gait_arg(const py::object& gait) {
  if (gait.is_none()) return read_gait_file(initial_gait_path());
  if (py::isinstance<py::dict>(gait)) return gait_from_config(config_node(gait, "gait", "policy"));
  return read_gait_file(py::str(gait).cast<std::string>());
}

AcquisitionParams acquisition_arg(const py::object& policy) {
  AcquisitionParams a;
  if (policy.is_none()) return a;
  const auto d = policy.cast<py::dict>();
  double* fields[] = {&a.slowdown_dist, &a.slowdown_factor, &a.capture_angle, &a.capture_dist,
                      &a.turn_cutoff};
  const auto& names = AcquisitionParams::names();
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k).cast<std::string>();
    std::size_t i = 0;
    while (i < names.size() && names[i] != key) ++i;
    if (i == names.size())
      throw py::value_error("policy: '" + key + "' is not an acquisition parameter");
    *fields[i] = py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
  }
  return a;
}

// Fig. 4's behaviour on a robot, with its three sensor noise streams of its own.
class PyAcquisition {
 public:
  PyAcquisition(py::object robot, const GaitParams& gait, const AcquisitionParams& params,
                const PerceptionConfig& perception, std::uint64_t seed)
      : owner_(std::move(robot)),
        perception_rng_(std::make_unique<Rng>(ball_perception_rng(Seed(seed)))),
        localisation_rng_(std::make_unique<Rng>(localisation_rng(Seed(seed)))),
        imu_rng_(std::make_unique<Rng>(imu_rng(Seed(seed)))) {
    Robot& r = owner_.cast<PyRobot&>().robot();
    if (!r.robot_model().has_ball()) throw py::value_error("the behaviour needs a scene with a ball");
    behaviour_ = std::make_unique<AcquisitionBehaviour>(r, gait, params, perception,
                                                        BehaviourSettings{}, *perception_rng_,
                                                        *localisation_rng_, *imu_rng_);
    behaviour_->begin_trial();
  }
  py::dict step(int frames) {
    if (frames < 1) throw py::value_error("frames: a whole number >= 1");
    Robot& r = owner_.cast<PyRobot&>().robot();
    std::vector<std::string> events;
    int camera_frames = 0, ran = 0;
    bool over = false;
    {
      py::gil_scoped_release release;
      while (ran < frames && !over) {
        const BehaviourFrame f = behaviour_->step();
        for (const char* e : f.events) events.emplace_back(e);
        camera_frames += f.camera_frame ? 1 : 0;
        over = f.trial_over;
        r.step_frame();
        ++ran;
      }
    }
    py::dict d;
    d["frames"] = ran;
    d["events"] = events;
    d["camera_frames"] = camera_frames;
    d["trial_over"] = over;
    d["state"] = std::string(state_name(behaviour_->state()));
    return d;
  }
  AcquisitionBehaviour& behaviour() { return *behaviour_; }

 private:
  py::object owner_;  // keeps the robot alive
  std::unique_ptr<Rng> perception_rng_, localisation_rng_, imu_rng_;
  std::unique_ptr<AcquisitionBehaviour> behaviour_;
};

}  // namespace

void bind_robot(py::module_& parent) {
  py::module_ m = parent.def_submodule("robot", "The simulated ERS-7 (src/robot/, docs/robot-model.md)");
  py::list names;
  std::vector<double> lower, upper, speed;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointInfo& info = joint_info(joint(i));
    names.append(std::string(info.name));
    lower.push_back(info.lower_deg);
    upper.push_back(info.upper_deg);
    speed.push_back(info.max_speed_deg_s);
  }
  const auto n = static_cast<py::ssize_t>(kNumJoints);
  m.attr("JOINTS") = py::tuple(names);
  m.attr("JOINT_LOWER_DEG") = py::array_t<double>(n, lower.data());
  m.attr("JOINT_UPPER_DEG") = py::array_t<double>(n, upper.data());
  m.attr("JOINT_MAX_SPEED_DEG_S") = py::array_t<double>(n, speed.data());
  m.attr("FRAME_SECONDS") = RobotModel::kFrameSeconds;
  m.def("default_stance", [] { return angles_array(default_stance()); },
        "The level stance reset() uses by default (degrees, JOINTS order)");

  py::class_<PyRobot>(m, "Robot", "One ERS-7 in its scene: 'field' (models/scene.xml: the 2004 "
                                  "field and the ball), 'flat' (the robot alone) or an MJCF path")
      .def(py::init<const std::string&>(), py::arg("scene") = "field")
      .def(
          "reset",
          [](PyRobot& r, double x, double y, double heading, const py::object& stance,
             const py::object& ball) {
            const JointAngles s = stance.is_none() ? default_stance() : angles_arg(stance, "stance");
            if (ball.is_none()) {
              py::gil_scoped_release release;
              r.robot().reset(x, y, heading, s);
            } else {
              const auto b = ball.cast<std::pair<double, double>>();
              py::gil_scoped_release release;
              r.robot().reset(x, y, heading, s, b.first, b.second);
            }
          },
          py::arg("x_mm") = 0.0, py::arg("y_mm") = 0.0, py::arg("heading_deg") = 0.0,
          py::arg("stance") = py::none(), py::arg("ball") = py::none(),
          "Stands the robot at (x, y) facing heading with its joints at `stance`, the ball (if "
          "given, (x, y) in mm) at rest, and lets it settle; time_s is 0 afterwards")
      .def(
          "step",
          [](PyRobot& r, const py::object& targets, int frames) {
            if (frames < 1) throw py::value_error("frames: a whole number >= 1");
            if (!targets.is_none()) r.robot().set_targets_deg(angles_arg(targets, "targets"));
            py::gil_scoped_release release;
            for (int i = 0; i < frames; ++i) r.robot().step_frame();
          },
          py::arg("targets") = py::none(), py::arg("frames") = 1,
          "Sets the 16 joint targets (degrees; None keeps the current ones) and runs `frames` "
          "8 ms control frames (servos advance velocity-limited, then physics)")
      .def_property_readonly("targets", [](const PyRobot& r) { return angles_array(r.robot().servos().targets()); },
                             "The joint targets (clamped to the joint limits, as Sony's software does)")
      .def_property_readonly("joint_angles", [](const PyRobot& r) { return angles_array(r.robot().joint_positions_deg()); },
                             "The 16 joint positions (degrees, JOINTS order)")
      .def_property_readonly("time_s", [](const PyRobot& r) { return r.robot().time_s(); })
      .def_property_readonly("frames", [](const PyRobot& r) { return r.robot().frames(); })
      .def_property_readonly("torso_pose", [](const PyRobot& r) {
        const TorsoPose p = r.robot().torso_pose();
        py::dict d;
        d["x_mm"] = p.x_mm; d["y_mm"] = p.y_mm; d["z_mm"] = p.z_mm;
        d["heading_deg"] = p.heading_deg; d["pitch_deg"] = p.pitch_deg; d["roll_deg"] = p.roll_deg;
        d["tilt_deg"] = p.tilt_deg;
        return d;
      })
      .def_property_readonly("torso_velocity", [](const PyRobot& r) {
        const TorsoVelocity v = r.robot().torso_velocity();
        py::dict d;
        d["vx_mm_s"] = v.vx_mm_s; d["vy_mm_s"] = v.vy_mm_s; d["vz_mm_s"] = v.vz_mm_s;
        d["forward_mm_s"] = v.forward_mm_s; d["left_mm_s"] = v.left_mm_s;
        d["yaw_rate_deg_s"] = v.yaw_rate_deg_s;
        return d;
      })
      .def_property_readonly("has_ball", [](const PyRobot& r) { return r.robot().robot_model().has_ball(); })
      .def_property_readonly("ball", [](const PyRobot& r) {
        const Robot::BallState b = r.robot().ball();
        py::dict d;
        d["x_mm"] = b.x_mm; d["y_mm"] = b.y_mm; d["z_mm"] = b.z_mm;
        d["vx_mm_s"] = b.vx_mm_s; d["vy_mm_s"] = b.vy_mm_s;
        return d;
      })
      .def_property_readonly("ball_in_body_mm", [](const PyRobot& r) {
        const Vec3mm b = r.robot().ball_in_body_mm();
        return py::make_tuple(b.x, b.y, b.z);
      }, "The ball's centre in the body frame (mm: x forward, y left, z up)")
      .def("place_ball", [](PyRobot& r, double x, double y) { r.robot().place_ball(x, y); },
           py::arg("x_mm"), py::arg("y_mm"))
      .def_property_readonly("fallen", [](const PyRobot& r) { return r.robot().fallen(); })
      .def_property_readonly("chin_contact", [](const PyRobot& r) { return r.robot().chin_contact(); })
      .def_property_readonly("paw_contacts", [](const PyRobot& r) {
        const auto c = r.robot().paw_contacts();
        return py::make_tuple(c[0], c[1], c[2], c[3]);
      })
      .def_property_readonly("accelerometer_m_s2", [](const PyRobot& r) {
        const auto a = r.robot().accelerometer_m_s2();
        return py::make_tuple(a[0], a[1], a[2]);
      })
      .def_property_readonly("warnings", [](const PyRobot& r) { return r.robot().warnings(); })
      .def_property_readonly("scene", [](const PyRobot& r) { return r.robot().robot_model().path(); })
      .def(
          "render",
          [](PyRobot& r, int width, int height, const std::string& camera, double distance_m,
             double azimuth_deg, double elevation_deg) {
            RenderView view;
            view.kind = render_view_kind(camera, "camera");
            view.distance_m = distance_m;
            view.azimuth_deg = azimuth_deg;
            view.elevation_deg = elevation_deg;
            if (!(distance_m > 0) || !std::isfinite(distance_m) || !std::isfinite(azimuth_deg) ||
                !std::isfinite(elevation_deg))
              throw py::value_error("render: distance_m > 0, azimuth_deg and elevation_deg finite");
            return r.render(width, height, view);
          },
          py::arg("width") = 480, py::arg("height") = 360, py::arg("camera") = "follow",
          py::arg("distance_m") = 0.9, py::arg("azimuth_deg") = 150.0,
          py::arg("elevation_deg") = -25.0,
          "A picture of the scene as it is now: a (height, width, 3) uint8 RGB array, drawn off "
          "screen by MuJoCo on Mesa's software OpenGL (robot/scene_render.hpp). camera='follow' "
          "looks at the torso from distance_m, azimuth_deg relative to the heading (180 = from "
          "behind) and elevation_deg; camera='head' is the robot's own camera (its image is "
          "208 x 160 on the ERS-7). Changes nothing in the simulation.")
      .def(
          "camera",
          [](py::object self, std::uint64_t seed, const py::object& perception) {
            const PerceptionConfig c = perception.is_none()
                                           ? PerceptionConfig{}
                                           : load_perception_config(py::str(perception).cast<std::string>());
            return PyCamera(std::move(self), c, seed);
          },
          py::arg("seed") = 0, py::arg("perception") = py::none(),
          "The camera's ball detector on this robot (its noise drawn from `seed`), with the "
          "settings of a perception file (configs/perception.yaml) or the defaults");

  py::class_<PyCamera>(m, "Camera", "The ball detector of a robot's camera (robot/perception.hpp)")
      .def("observe", &PyCamera::observe,
           "The percept of the current frame: seen, valid, angle_deg, distance_mm, image "
           "position, diameter_px, ...")
      .def_property_readonly("due", &PyCamera::due, "A camera frame is due at the robot's time")
      .def("true_ball", &PyCamera::true_ball, "The ball's true angle and distance")
      .def("visibility", &PyCamera::visibility,
           "visible, behind, outside_fov, too_far, occluded or missed")
      .def("reset", &PyCamera::reset, "Forgets the ball and restarts the frame clock");

  py::class_<WalkEngine>(m, "Walk", "Kohl & Stone's trot (robot/walk_engine.hpp) on a gait")
      .def(py::init([](const py::object& gait) { return WalkEngine(gait_arg(gait)); }),
           py::arg("gait") = py::none(),
           "On a gait file (configs/gait-learned.yaml), a gait {parameter: value}, or the "
           "hand-tuned initial gait (None)")
      .def(
          "command",
          [](WalkEngine& w, double forward, double turn, double sideways) {
            w.command(WalkCommand{forward, turn, sideways});
          },
          py::arg("forward") = 1.0, py::arg("turn") = 0.0, py::arg("sideways") = 0.0,
          "The command the walk moves toward (fractions of full speed)")
      .def(
          "next_targets",
          [](WalkEngine& w, const py::handle& others) {
            return angles_array(w.step(RobotModel::kFrameSeconds, angles_arg(others, "others")));
          },
          py::arg("others"),
          "Advances the walk one 8 ms frame and returns the 16 joint targets: the legs from the "
          "loci, the other joints copied from `others` (for an agent that sends them itself)")
      .def("stop", &WalkEngine::stop)
      .def_property_readonly("stopped", &WalkEngine::stopped)
      .def(
          "step",
          [](WalkEngine& w, PyRobot& r, int frames) {
            if (frames < 1) throw py::value_error("frames: a whole number >= 1");
            py::gil_scoped_release release;
            for (int i = 0; i < frames; ++i) {
              w.step(r.robot());
              r.robot().step_frame();
            }
          },
          py::arg("robot"), py::arg("frames") = 1,
          "Runs `frames` frames of walking: each sets the robot's leg targets, then steps it")
      .def("stance", [](const WalkEngine& w) { return angles_array(w.stance(default_stance())); },
           "The walk's own stance (legs on the locus centres), the head as default_stance's")
      .def_property_readonly("nominal_speed_mm_s", &WalkEngine::nominal_speed_mm_s);

  py::class_<PyAcquisition>(m, "Acquisition",
                            "Fidelman & Stone's Fig. 4 ball acquisition on a robot "
                            "(tasks/acquisition_behaviour.hpp)")
      .def(py::init([](py::object robot, const py::object& gait, const py::object& policy,
                       const py::object& perception, std::uint64_t seed) {
             const PerceptionConfig c =
                 perception.is_none() ? PerceptionConfig{}
                                      : load_perception_config(py::str(perception).cast<std::string>());
             return std::make_unique<PyAcquisition>(std::move(robot), gait_arg(gait),
                                                    acquisition_arg(policy), c, seed);
           }),
           py::arg("robot"), py::arg("gait") = py::none(), py::arg("policy") = py::none(),
           py::arg("perception") = py::none(), py::arg("seed") = 0,
           "The behaviour on `robot` (a field scene), walking on `gait` (a gait file or dict; "
           "None: configs/gait-initial.yaml), with the acquisition parameters `policy` (a dict "
           "of slowdown_dist, slowdown_factor, capture_angle, capture_dist, turn_cutoff; "
           "missing ones keep their defaults) and the senses of `perception` (a file, or the "
           "defaults), their noise drawn from `seed`. A trial has begun.")
      .def("step", &PyAcquisition::step, py::arg("frames") = 1,
           "Runs up to `frames` 8 ms frames (each: the behaviour decides and sets the targets, "
           "then the robot steps), stopping early when the trial is over; returns {frames, "
           "events, camera_frames, trial_over, state}")
      .def("begin_trial", [](PyAcquisition& a) { a.behaviour().begin_trial(); },
           "A new trial: back to locating the ball")
      .def_property_readonly("state", [](PyAcquisition& a) { return std::string(state_name(a.behaviour().state())); })
      .def_property_readonly("attempted", [](PyAcquisition& a) { return a.behaviour().attempted(); })
      .def_property_readonly("captured", [](PyAcquisition& a) { return a.behaviour().captured(); })
      .def_property_readonly("sensed_tilt_deg", [](PyAcquisition& a) { return a.behaviour().sensed_tilt_deg(); });
}

}  // namespace laylearn::python
