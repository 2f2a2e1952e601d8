#include "tasks/gait_traversal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "robot/gait_file.hpp"
#include "robot/gait_params.hpp"
#include "robot/localisation.hpp"
#include "robot/pose_filter.hpp"
#include "robot/robot.hpp"
#include "robot/walk_engine.hpp"
#include "tasks/traversal_summary.hpp"
#include "tasks/traversal_trace.hpp"

namespace laylearn {

namespace {
constexpr double kRad = std::numbers::pi / 180.0;
constexpr double kFrame = RobotModel::kFrameSeconds;
constexpr double kCameraPeriod = 1.0 / 30.0;
// Where the ball is parked while the gait is learned: a corner, out of every lane.
constexpr double kBallParkX = 2000, kBallParkY = 1300;

// One robot walking one policy's traversals.
class TraversalWorker final : public Worker {
 public:
  TraversalWorker(const GaitTraversalTask& task, std::shared_ptr<const RobotModel> model)
      : task_(task), s_(task.settings()), robot_(std::move(model)) {}

  std::vector<TrialOutcome> evaluate(const Policy& policy, int trials, const Seed& seed,
                                     const TrialCallback& on_trial) override {
    const GaitParams gait = GaitParams::from_policy(task_.space(), policy);
    Rng start(seed.child("start"));
    const double x0 = s_.lane_x_mm + start.normal(0, s_.start_noise_mm);
    const double y0 = -s_.turnaround_mm + start.normal(0, s_.start_noise_mm);
    const double h0 = 90 + start.normal(0, s_.start_noise_deg);
    walk_ = std::make_unique<WalkEngine>(gait);
    robot_.reset(x0, y0, h0, walk_->stance(default_stance()), kBallParkX, kBallParkY);
    std::vector<TrialOutcome> out;
    double direction = 1;
    trace_.clear();
    trace_t_ = 0;
    recorder_.reset();
    if (task_.body_trace() != BodyTraceRate::off) {
      recorder_.emplace(robot_);
      trace_ += trace_geometry_line(robot_, s_.camera);
    }
    for (int k = 0; k < trials; ++k) {
      out.push_back(traverse(direction, seed.child(static_cast<std::uint64_t>(k)), k > 0, k));
      trace_t_ += out.back().robot_seconds;
      if (on_trial) on_trial(k, out.back());
      direction = -direction;
    }
    if (task_.tracing()) task_.traces().put(seed.value(), std::move(trace_));
    return out;
  }

 private:
  // One traversal toward the landmark at y = direction * landmark_y. Robot time is measured
  // from here; the timed stretch is the robot's own measurement from its filtered localisation.
  // With tracing on, a line of trial k at every camera frame (and every servo frame with
  // full-body tracing at that rate); its time is robot time since the evaluation began.
  TrialOutcome traverse(double direction, const Seed& seed, bool turn_first, int k) {
    Rng rng = localisation_rng(seed);
    Localisation loc(robot_, s_.localisation, rng);
    PoseFilter filter(s_.filter_tau_s);
    const double t0 = robot_.time_s();
    double robot_seconds = 0;
    double next_sample = t0;
    const double target_x = s_.lane_x_mm, target_y = direction * s_.landmark_y_mm;
    const auto progress = [&](double y) { return direction * y; };
    const double start_progress = progress(robot_.torso_pose().y_mm);
    double t_start = -1, t_end = -1, true_start = -1, true_end = -1;
    bool fell = false, timed_out = false, turning = turn_first, unstable = false, arrived = false;
    const int warnings0 = robot_.warnings();
    double covered = 0;
    const double limit = s_.time_limit_s;
    const bool tracing = task_.tracing();
    const bool every_frame = task_.body_trace() == BodyTraceRate::servo;
    const BodyPoseRecorder* bodies = recorder_ ? &*recorder_ : nullptr;
    std::vector<const char*> events;
    for (;;) {
      const double t = robot_.time_s() - t0;
      const bool sample = robot_.time_s() >= next_sample;
      if (sample) {
        filter.update(loc.estimate(robot_), kCameraPeriod);
        next_sample += kCameraPeriod;
        const Pose2D& p = filter.pose();
        const double p_est = progress(p.y_mm);
        const double p_true = progress(robot_.torso_pose().y_mm);
        if (t_start < 0 && p_est >= -s_.timed_half_mm) {
          t_start = t;
          events.push_back("timing_start");
        }
        if (t_start >= 0 && t_end < 0 && p_est >= s_.timed_half_mm) {
          t_end = t;
          events.push_back("timing_end");
        }
        if (true_start < 0 && p_true >= -s_.timed_half_mm) true_start = t;
        if (true_start >= 0 && true_end < 0 && p_true >= s_.timed_half_mm) true_end = t;
        if (t_end < 0) covered = std::clamp(p_est + s_.timed_half_mm, 0.0, 2 * s_.timed_half_mm);
        const double desired = std::atan2(target_y - p.y_mm, target_x - p.x_mm) / kRad;
        const double err = wrap_deg(desired - p.heading_deg);
        if (turning && std::abs(err) < 0.5 * s_.turn_in_place_deg) turning = false;
        if (turning || std::abs(err) > s_.turn_in_place_deg) {
          walk_->command({0.0, err > 0 ? 1.0 : -1.0, 0.0});
        } else {
          walk_->command({1.0, std::clamp(err / s_.steer_gain_deg, -1.0, 1.0), 0.0});
        }
        // Done once past the turnaround line beyond the timed stretch.
        if (t_end >= 0 && p_est >= s_.turnaround_mm) {
          arrived = true;
          if (tracing) trace_line(t, k, turning, events, bodies);
          break;
        }
      }
      if (tracing && (sample || every_frame)) trace_line(t, k, turning, events, bodies);
      if (t >= limit + (t_end >= 0 ? 5.0 : 0.0)) {
        timed_out = t_end < 0;
        if (tracing && timed_out) {
          events.push_back("time_out");
          trace_line(t, k, turning, events, bodies);
        }
        break;
      }
      walk_->step(robot_);
      robot_.step_frame();
      // A simulation that went unstable (MuJoCo warned and reset its state) ends the traversal
      // like a fall: what it measured after that is not a walk.
      if (robot_.warnings() > warnings0) unstable = true;
      if (robot_.fallen() || unstable) {
        fell = true;
        if (tracing) {
          events.push_back(unstable ? "unstable" : "fall");
          trace_line(robot_.time_s() - t0, k, turning, events, bodies);
        }
        break;
      }
    }
    robot_seconds = robot_.time_s() - t0;
    TrialOutcome o;
    const double length = 2 * s_.timed_half_mm;
    const bool finished = t_end > t_start && !unstable;
    o.value = finished ? length / (t_end - t_start) : (unstable ? 0.0 : covered / limit);
    o.detail = {{"direction", direction > 0 ? "+y" : "-y"},
                {"fell", fell},
                {"timed_out", timed_out},
                {"unstable", unstable},
                {"timed_mm", finished ? length : covered},
                {"clamped_targets", walk_->report().clamped_targets},
                // Where the robot truly began, along its direction (mm; the start line is at
                // -timed_half_mm, the put-down point at -turnaround_mm).
                {"start_progress_mm", std::round(start_progress * 10) / 10}};
    if (finished) o.detail["timed_s"] = t_end - t_start;
    if (true_end > true_start) o.detail["true_speed_mm_s"] = length / (true_end - true_start);
    if (!arrived) {
      // Fallen, unstable or out of time short of the turnaround line: picked up and put down at
      // the start of the next traversal, facing its far landmark. (Left where it stopped, a
      // robot that never left the start would begin the way back already past both lines.)
      const double next = -direction;
      robot_.reset(s_.lane_x_mm, -next * s_.turnaround_mm, next > 0 ? 90 : -90,
                   walk_->stance(default_stance()), kBallParkX, kBallParkY);
      *walk_ = WalkEngine(walk_->gait());
      robot_seconds += robot_.options().settle_s;
    }
    o.robot_seconds = robot_seconds;
    return o;
  }

  void trace_line(double t, int k, bool turning, std::vector<const char*>& events,
                  const BodyPoseRecorder* bodies) {
    trace_ += traversal_trace_line(trace_t_ + t, k, robot_, turning, events, bodies);
    events.clear();
  }

  const GaitTraversalTask& task_;
  const TraversalSettings& s_;
  Robot robot_;
  std::unique_ptr<WalkEngine> walk_;
  std::string trace_;
  double trace_t_ = 0;  // robot time of the evaluation's traversals before this one
  std::optional<BodyPoseRecorder> recorder_;
};
}  // namespace

GaitTraversalTask::GaitTraversalTask(ParameterSpace space, TraversalSettings settings)
    : space_(std::move(space)), settings_(std::move(settings)) {
  GaitParams::from_policy(space_, space_.initial());  // the space must hold the 12 gait parameters
  model_ = RobotModel::load(settings_.scene.empty() ? default_scene_path() : settings_.scene);
}

TraversalSettings read_traversal_settings(const ConfigNode& node, const std::filesystem::path& config_dir) {
  node.check_keys({"name", "lane_x_mm", "landmark_y_mm", "timed_distance_mm", "turnaround_mm",
                   "time_limit_s", "steer_gain_deg", "turn_in_place_deg", "start_noise_mm",
                   "start_noise_deg", "filter_tau_s", "scene", "perception"});
  TraversalSettings s;
  const auto positive = [&](const char* key, double fallback) {
    const double v = node.get_double(key, fallback);
    if (!(v > 0)) node.at(key).fail("a number > 0");
    return v;
  };
  const auto non_negative = [&](const char* key, double fallback) {
    const double v = node.get_double(key, fallback);
    if (v < 0) node.at(key).fail("a number >= 0");
    return v;
  };
  s.lane_x_mm = node.get_double("lane_x_mm", s.lane_x_mm);
  if (std::abs(s.lane_x_mm) > 2000) node.at("lane_x_mm").fail("a lane on the field, within [-2000, 2000] mm");
  s.landmark_y_mm = positive("landmark_y_mm", s.landmark_y_mm);
  s.timed_half_mm = positive("timed_distance_mm", 2 * s.timed_half_mm) / 2;
  s.turnaround_mm = positive("turnaround_mm", s.turnaround_mm);
  if (s.turnaround_mm <= s.timed_half_mm || s.turnaround_mm >= 1400) {
    const std::string why = "a number between half the timed distance (" + std::to_string(s.timed_half_mm) +
                            ") and 1400 mm (the walls stand at 1450 mm)";
    if (node.has("turnaround_mm")) node.at("turnaround_mm").fail(why);
    node.at("timed_distance_mm").fail("a distance shorter than twice turnaround_mm");
  }
  s.time_limit_s = positive("time_limit_s", s.time_limit_s);
  s.steer_gain_deg = positive("steer_gain_deg", s.steer_gain_deg);
  s.turn_in_place_deg = positive("turn_in_place_deg", s.turn_in_place_deg);
  s.start_noise_mm = non_negative("start_noise_mm", s.start_noise_mm);
  s.start_noise_deg = non_negative("start_noise_deg", s.start_noise_deg);
  s.filter_tau_s = positive("filter_tau_s", s.filter_tau_s);
  if (node.has("scene")) {
    s.scene = node.at("scene").as_existing_file(config_dir, "an existing MJCF scene file").string();
  }
  const std::string perception =
      node.has("perception")
          ? node.at("perception")
                .as_existing_file(config_dir, "an existing perception config file")
                .string()
          : configs_dir() + "/perception.yaml";
  const PerceptionConfig config = load_perception_config(perception);
  s.localisation = config.localisation;
  s.camera = config.camera;
  return s;
}

std::unique_ptr<Task> make_gait_traversal(const ConfigNode& node, const ParameterSpace& space,
                                          const std::filesystem::path& config_dir) {
  TraversalSettings settings = read_traversal_settings(node, config_dir);
  try {
    return std::make_unique<GaitTraversalTask>(space, std::move(settings));
  } catch (const std::invalid_argument& e) {
    node.fail("a space holding the 12 gait parameters (docs/gait.md)", e.what());
  }
}

nlohmann::ordered_json GaitTraversalTask::summarise(std::span<const TrialOutcome> trials) const {
  nlohmann::ordered_json j = Task::summarise(trials);
  const TraversalSummary sum = TraversalSummary::of(trials);
  j["gait_traversal"] = {{"speeds_mm_s", sum.speeds_mm_s}, {"falls", sum.falls}};
  return j;
}

std::unique_ptr<Worker> GaitTraversalTask::make_worker() const {
  return std::make_unique<TraversalWorker>(*this, model_);
}

}  // namespace laylearn
