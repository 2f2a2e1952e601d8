// The step of Ers7Joints-v0 (python/laylearn/envs.py) in C++: one robot's step for the
// environment, and n robots' steps on C++ threads for its vector form (JointsStepper), with the
// GIL released.
// Both run the same function, so a robot of the vector environment moves exactly as the
// environment's robot does with the same seed and actions.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "bindings.hpp"
#include "robot/capture_motion.hpp"
#include "robot_objects.hpp"

namespace laylearn::python {
namespace {

constexpr std::size_t kObservationSize = kNumJoints + 9;

struct StepResult {
  double walked_m = 0;  // along the torso's heading, summed frame by frame
  bool captured = false, fallen = false;
  int frames = 0;
};

// The capture sensor's reading (robot/capture_motion.hpp): the neck-tilt target at or below the
// capture's threshold (captured_above_tilt_deg, -73 deg) while the joint stalls above it, the ball's centre 40 to 160 mm in front of the torso
// origin and within 60 mm of its midline.
bool captured(const Robot& r) {
  const std::size_t tilt = index(JointId::neck_tilt);
  const Vec3mm b = r.ball_in_body_mm();
  const double threshold = CaptureSettings{}.captured_above_tilt_deg;
  return r.servos().targets().deg[tilt] <= threshold && r.joint_positions_deg().deg[tilt] > threshold &&
         b.x >= 40 && b.x <= 160 && std::abs(b.y) <= 60;
}

// The targets, then up to `frame_skip` 8 ms frames, stopping after the frame in which the ball
// is captured, the robot falls or `frames_left` runs out; the camera observes when a frame is due.
StepResult joints_step(Robot& robot, PyCamera& camera, const JointAngles& targets, int frame_skip,
                       int frames_left) {
  StepResult out;
  robot.set_targets_deg(targets);
  for (int k = 0; k < frame_skip; ++k) {
    robot.step_frame();
    out.walked_m += robot.torso_velocity().forward_mm_s * RobotModel::kFrameSeconds / 1000;
    if (camera.due()) camera.observe_now();
    ++out.frames;
    out.captured = captured(robot);
    out.fallen = robot.fallen();
    if (out.captured || out.fallen || out.frames >= frames_left) break;
  }
  return out;
}

// The 25 numbers of the observation (envs.py's Ers7JointsEnv docstring).
void observation(const Robot& r, const BallPercept& p, double* out) {
  const JointAngles j = r.joint_positions_deg();
  std::copy(j.deg.begin(), j.deg.end(), out);
  const TorsoPose pose = r.torso_pose();
  const TorsoVelocity v = r.torso_velocity();
  const double rest[] = {pose.roll_deg, pose.pitch_deg, pose.heading_deg, v.forward_mm_s,
                         v.left_mm_s, v.yaw_rate_deg_s, p.seen ? 1.0 : 0.0,
                         p.seen ? p.ball.angle_deg : 0.0, p.seen ? p.ball.distance_mm : 0.0};
  std::copy(std::begin(rest), std::end(rest), out + kNumJoints);
}

py::dict result_dict(const StepResult& s, const Robot& r) {
  py::dict d;
  d["walked_m"] = s.walked_m;
  d["captured"] = s.captured;
  d["fallen"] = s.fallen;
  d["frames"] = s.frames;
  d["time_s"] = r.time_s();
  return d;
}

// Threads that stay between steps: a step hands each its share of the robots and waits for all
// of them. Starting threads anew every step cost about 100 us of a 190 us step of 2 robots, and
// waking a sleeping thread tens of microseconds more, so a worker spins for a while (about
// 0.2 ms) on the step counter before it sleeps, and the caller spins for the workers likewise.
// Worker w (1..n-1) runs jobs w, w + n, ...; the calling thread runs jobs 0, n, ...
class StepPool {
 public:
  explicit StepPool(int threads) {
    for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
  }
  ~StepPool() {
    {
      std::lock_guard lock(mutex_);
      stop_.store(true);
    }
    wake_.notify_all();
  }
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs job(i) for i in 0..n-1 across the threads; returns when every job is done.
  void run(std::size_t n, const std::function<void(std::size_t)>& job) {
    const std::size_t stride = workers_.size() + 1;
    job_ = &job;
    jobs_ = n;
    pending_.store(workers_.size());
    {
      std::lock_guard lock(mutex_);
      generation_.fetch_add(1);  // publishes job_ and jobs_ to the workers
    }
    wake_.notify_all();
    for (std::size_t i = 0; i < n; i += stride) job(i);
    for (int spin = 0; pending_.load() != 0 && spin < kSpins; ++spin) std::this_thread::yield();
    if (pending_.load() != 0) {
      std::unique_lock lock(mutex_);
      done_.wait(lock, [this] { return pending_.load() == 0; });
    }
  }

 private:
  static constexpr int kSpins = 2000;  // yields, about 0.2 ms on the 2-core machine

  void work(int w) {
    std::uint64_t seen = 0;
    for (;;) {
      int spin = 0;
      while (generation_.load() == seen && !stop_.load() && spin < kSpins) {
        std::this_thread::yield();
        ++spin;
      }
      if (generation_.load() == seen && !stop_.load()) {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
      }
      if (stop_.load()) return;
      seen = generation_.load();
      const std::size_t stride = workers_.size() + 1;
      for (std::size_t i = static_cast<std::size_t>(w); i < jobs_; i += stride) (*job_)(i);
      if (pending_.fetch_sub(1) == 1) {
        std::lock_guard lock(mutex_);
        done_.notify_one();
      }
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t jobs_ = 0;
  std::atomic<std::size_t> pending_{0};
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> stop_{false};
  std::vector<std::jthread> workers_;  // last: joined (after stop_) before the rest goes
};

int positive(int v, const char* what) {
  if (v < 1) throw py::value_error(std::string(what) + ": a whole number >= 1");
  return v;
}

py::dict step_many(StepPool& pool, const std::vector<PyCamera*>& cameras, const py::handle& targets,
                   int frame_skip, const std::vector<int>& frames_left) {
  const std::size_t n = cameras.size();
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(targets);
  if (!a || a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(n) ||
      a.shape(1) != static_cast<py::ssize_t>(kNumJoints)) {
    throw py::value_error("targets: an array of shape (" + std::to_string(n) +
                          ", 16), one row of joint targets per robot");
  }
  if (frames_left.size() != n) throw py::value_error("frames_left: one number per robot");
  positive(frame_skip, "frame_skip");
  std::vector<JointAngles> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (cameras[i] == nullptr) throw py::value_error("cameras: None in the list");
    positive(frames_left[i], "frames_left");
    t[i] = angles_arg(a[py::make_tuple(static_cast<py::ssize_t>(i), py::ellipsis())], "targets");
    for (std::size_t j = 0; j < i; ++j) {
      if (&cameras[j]->robot() == &cameras[i]->robot())
        throw py::value_error("cameras: two on one robot");
    }
  }
  std::vector<StepResult> results(n);
  std::vector<std::exception_ptr> errors(n);
  {
    py::gil_scoped_release release;
    pool.run(n, [&](std::size_t i) {
      try {
        results[i] = joints_step(cameras[i]->robot(), *cameras[i], t[i], frame_skip, frames_left[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  }
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  const auto rows = static_cast<py::ssize_t>(n);
  Array obs({rows, static_cast<py::ssize_t>(kObservationSize)}), walked(rows), time(rows);
  py::array_t<bool> caught(rows), fell(rows);
  py::array_t<int> frames(rows);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    observation(cameras[i]->robot(), cameras[i]->last(), obs.mutable_data(k, 0));
    walked.mutable_at(k) = results[i].walked_m;
    caught.mutable_at(k) = results[i].captured;
    fell.mutable_at(k) = results[i].fallen;
    frames.mutable_at(k) = results[i].frames;
    time.mutable_at(k) = cameras[i]->robot().time_s();
  }
  py::dict d;
  d["observation"] = obs;
  d["walked_m"] = walked;
  d["captured"] = caught;
  d["fallen"] = fell;
  d["frames"] = frames;
  d["time_s"] = time;
  return d;
}

}  // namespace

void bind_joints_env(py::module_& m) {
  m.def(
      "joints_observation",
      [](PyCamera& camera) {
        Array out(static_cast<py::ssize_t>(kObservationSize));
        observation(camera.robot(), camera.last(), out.mutable_data());
        return out;
      },
      py::arg("camera"),
      "Ers7Joints-v0's observation of the camera's robot, with the camera's last percept");
  m.def(
      "joints_step",
      [](PyCamera& camera, const py::handle& targets, int frame_skip, int frames_left) {
        const JointAngles t = angles_arg(targets, "targets");
        positive(frame_skip, "frame_skip");
        positive(frames_left, "frames_left");
        StepResult s;
        {
          py::gil_scoped_release release;
          s = joints_step(camera.robot(), camera, t, frame_skip, frames_left);
        }
        return result_dict(s, camera.robot());
      },
      py::arg("camera"), py::arg("targets"), py::arg("frame_skip"), py::arg("frames_left"),
      "One Ers7Joints-v0 step of the camera's robot: {walked_m, captured, fallen, frames, time_s}");
  py::class_<StepPool>(m, "JointsStepper",
                       "Ers7Joints-v0 steps of many robots on threads that stay between steps "
                       "(the vector environment's; python/src/joints_env.cpp)")
      .def(py::init([](int threads) { return std::make_unique<StepPool>(positive(threads, "threads")); }),
           py::arg("threads") = 2)
      .def_property_readonly("threads", &StepPool::threads)
      .def(
          "step",
          [](StepPool& pool, const std::vector<PyCamera*>& cameras, const py::handle& targets,
             int frame_skip, const std::vector<int>& frames_left) {
            return step_many(pool, cameras, targets, frame_skip, frames_left);
          },
          py::arg("cameras"), py::arg("targets"), py::arg("frame_skip"), py::arg("frames_left"),
          "Steps n robots (one camera each, one row of targets each), the GIL released: "
          "{observation (n, 25), walked_m, captured, fallen, frames, time_s}, each robot exactly "
          "as joints_step would step it");
}

}  // namespace laylearn::python
