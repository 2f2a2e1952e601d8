#include "tasks/acquisition_worker.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "field/geometry.hpp"
#include "robot/body_trace.hpp"
#include "robot/walk_engine.hpp"
#include "tasks/acquisition_summary.hpp"
#include "tasks/ball_under_robot.hpp"

namespace laylearn {
namespace {

double r1(double v) { return std::round(v * 10) / 10; }

// With full-body tracing, `bodies` adds every body's pose and `blob` the box the detector
// measured in this line's camera frame.
nlohmann::ordered_json trace_line(double t, int trial, const Robot& robot,
                                  const AcquisitionBehaviour& b,
                                  const std::vector<const char*>& events,
                                  const BodyPoseRecorder* bodies = nullptr,
                                  const std::optional<ImageBlob>& blob = std::nullopt,
                                  const CameraSpec* camera = nullptr) {
  const TorsoPose p = robot.torso_pose();
  const Robot::BallState ball = robot.ball();
  const HeadAngles h = b.measured_head();
  const BallPercept& s = b.percept();
  nlohmann::ordered_json j;
  j["t"] = std::round(t * 1000) / 1000;
  j["trial"] = trial;
  j["robot"] = {{"x_mm", r1(p.x_mm)}, {"y_mm", r1(p.y_mm)}, {"heading_deg", r1(p.heading_deg)}};
  j["ball"] = {{"x_mm", r1(ball.x_mm)}, {"y_mm", r1(ball.y_mm)}};
  j["head"] = {
      {"tilt_deg", r1(h.tilt_deg)}, {"pan_deg", r1(h.pan_deg)}, {"nod_deg", r1(h.nod_deg)}};
  j["percept"] = {{"seen", s.seen},
                  {"angle_deg", r1(s.valid ? s.ball.angle_deg : 0)},
                  {"distance_mm", r1(s.valid ? s.ball.distance_mm : 0)},
                  {"at_image_edge", s.seen && s.at_image_edge}};
  if (blob && camera != nullptr) j["percept"]["blob"] = blob_json(*blob, *camera);
  j["state"] = state_name(b.state());
  j["events"] = nlohmann::ordered_json::array();
  for (const char* e : events) j["events"].push_back(e);
  if (bodies != nullptr) j["bodies"] = bodies->encode(robot);
  return j;
}

}  // namespace

AcquisitionWorker::AcquisitionWorker(const BallAcquisition& task)
    : task_(task),
      robot_(task.model()),
      stance_(WalkEngine(task.settings().gait).stance(default_stance())) {}

void AcquisitionWorker::place_at_random(Rng& rng) {
  const BallAcquisitionSettings& s = task_.settings();
  const double hx = field::kHalfLengthMm, hy = field::kHalfWidthMm;
  double rx = 0, ry = 0;
  do {
    rx = rng.uniform(-hx, hx);
    ry = rng.uniform(-hy, hy);
  } while (!inside_field(rx, ry) ||
           distance_to_nearest_wall_mm(rx, ry) < s.robot_wall_clearance_mm);
  const double heading = rng.uniform(-180, 180);
  double bx = 0, by = 0;
  do {
    bx = rng.uniform(-hx, hx);
    by = rng.uniform(-hy, hy);
  } while (!inside_field(bx, by) ||
           distance_to_nearest_wall_mm(bx, by) < s.ball_wall_clearance_mm ||
           std::hypot(bx - rx, by - ry) < s.min_separation_mm);
  robot_.reset(rx, ry, heading, stance_, bx, by);
}

std::vector<TrialOutcome> AcquisitionWorker::evaluate(const Policy& policy, int trials,
                                                      const Seed& seed,
                                                      const TrialCallback& on_trial) {
  const BallAcquisitionSettings& s = task_.settings();
  const AcquisitionParams params = AcquisitionParams::from_policy(task_.space(), policy);
  const double dt = RobotModel::kFrameSeconds;
  std::string trace;
  std::vector<TrialOutcome> out;
  // Full-body tracing reads the simulation and never changes it: the model's geometry once,
  // then the poses on every line (and a line every servo frame at the servo rate).
  const BodyTraceRate body_rate = task_.body_trace();
  std::optional<BodyPoseRecorder> recorder;
  if (body_rate != BodyTraceRate::off) {
    recorder.emplace(robot_);
    trace += trace_geometry_line(robot_, s.perception.camera);
  }
  const BodyPoseRecorder* bodies = recorder ? &*recorder : nullptr;

  // The world is set up from the seed alone, whatever this robot ran before.
  Rng first_placement(seed.child(0).child("placement"));
  place_at_random(first_placement);
  // re-seeded per trial
  Rng perception_stream(seed.child(0)), localisation_stream(seed.child(0)),
      imu_stream(seed.child(0));
  AcquisitionBehaviour behaviour(robot_, s.gait, params, s.perception, s.behaviour,
                                 perception_stream, localisation_stream, imu_stream);
  double t = 0;  // robot time since the evaluation started
  for (int k = 0; k < trials; ++k) {
    const Seed trial_seed = seed.child(static_cast<std::uint64_t>(k));
    perception_stream = ball_perception_rng(trial_seed);
    localisation_stream = localisation_rng(trial_seed);
    imu_stream = imu_rng(trial_seed);
    if (s.mode == AcquisitionMode::reset && k > 0) {
      Rng placement(trial_seed.child("placement"));
      place_at_random(placement);
      behaviour.restart_senses();
    }
    behaviour.begin_trial();
    const Robot::BallState ball0 = robot_.ball();
    const double wall_mm = distance_to_nearest_wall_mm(ball0.x_mm, ball0.y_mm);
    const BallPolar start = behaviour.true_ball();
    const double t0 = t;
    const TorsoPose pose0 = robot_.torso_pose();
    const int warnings0 = robot_.warnings();
    double attempt_t = -1;
    bool over = false, timed_out = false, fell = false, unstable = false;
    BallUnderRobotDetector under;
    std::vector<const char*> pending;
    while (!over) {
      const BehaviourFrame f = behaviour.step();
      pending.insert(pending.end(), f.events.begin(), f.events.end());
      if (attempt_t < 0 && behaviour.attempted()) attempt_t = t - t0;
      if (task_.tracing() && (f.camera_frame || body_rate == BodyTraceRate::servo)) {
        const std::optional<ImageBlob> blob =
            bodies != nullptr && f.camera_frame ? behaviour.exposed_blob() : std::nullopt;
        trace += trace_line(t, k, robot_, behaviour, pending, bodies, blob, &s.perception.camera)
                     .dump() +
                 "\n";
        pending.clear();
      }
      robot_.step_frame();
      t += dt;
      under.update(robot_.ball_in_body_mm(), dt);
      over = f.trial_over;
      if (!over && !behaviour.attempted() && t - t0 >= s.time_limit_s) {
        timed_out = over = true;
        pending.push_back("failure");
      }
      if (robot_.warnings() != warnings0) {
        // MuJoCo warned: a buffer was full (contacts or constraint rows dropped) or the state went
        // bad and MuJoCo reset it. What the physics did from here is not the robot's doing, so the
        // trial is lost unless the sensor had already reported a capture, and robot and ball are
        // put back where the trial began (the reset also clears the warning).
        robot_.reset(pose0.x_mm, pose0.y_mm, pose0.heading_deg, stance_, ball0.x_mm, ball0.y_mm);
        behaviour.restart_senses();
        unstable = true;
        pending.push_back("unstable");
        if (!over) pending.push_back("failure");
        over = true;
      } else if (robot_.fallen()) {
        // Stood up where it lies (a human would), the ball left where it is; the trial is lost
        // unless the sensor had already reported a capture.
        const TorsoPose p = robot_.torso_pose();
        const Robot::BallState b = robot_.ball();
        robot_.reset(p.x_mm, p.y_mm, p.heading_deg, stance_, b.x_mm, b.y_mm);
        behaviour.restart_senses();
        fell = true;
        if (!over) pending.push_back("failure");
        over = true;
      }
    }
    if (!pending.empty() && task_.tracing())
      trace += trace_line(t, k, robot_, behaviour, pending, bodies).dump() + "\n";

    TrialOutcome o;
    const auto& sensed = behaviour.sensed_truth();
    // On the distance as recorded (rounded), so that a record's flag and its
    // sensed_true_distance_mm agree.
    const bool under_chin =
        behaviour.captured() && sensed.has_value() && ball_under_chin(r1(sensed->distance_mm));
    const bool success = s.reward == AcquisitionReward::sensor ? behaviour.captured() : under_chin;
    o.value = success ? 1.0 : 0.0;
    o.robot_seconds = t - t0;
    o.detail["near_wall"] = wall_mm < s.near_wall_mm;
    o.detail["ball_wall_mm"] = r1(wall_mm);
    o.detail["start_ball_distance_mm"] = r1(start.distance_mm);
    o.detail["start_ball_angle_deg"] = r1(start.angle_deg);
    o.detail["attempted"] = behaviour.attempted();
    o.detail["timed_out"] = timed_out;
    o.detail["fell"] = fell;
    o.detail["ball_under_robot"] = under.detected();
    // Only when it happened (never on the committed scenes), so that every log written before the
    // check existed reads the same.
    if (unstable) o.detail["unstable"] = true;
    // A capture whose ball lay under the chin when the tilt was read (ground truth,
    // docs/acquisition.md "Captures under the chin"); false for every other trial.
    o.detail["captured_under_chin"] = under_chin;
    if (behaviour.attempted()) {
      o.detail["time_to_attempt_s"] = std::round(attempt_t * 1000) / 1000;
      o.detail["attempt_percept_distance_mm"] = r1(behaviour.attempt_percept().ball.distance_mm);
      o.detail["attempt_percept_angle_deg"] = r1(behaviour.attempt_percept().ball.angle_deg);
      o.detail["attempt_percept_at_image_edge"] = behaviour.attempt_percept().at_image_edge;
      o.detail["attempt_true_distance_mm"] = r1(behaviour.attempt_truth().distance_mm);
      o.detail["attempt_true_angle_deg"] = r1(behaviour.attempt_truth().angle_deg);
      o.detail["sensed_tilt_deg"] = r1(behaviour.sensed_tilt_deg());
      if (sensed) {
        o.detail["sensed_true_distance_mm"] = r1(sensed->distance_mm);
        o.detail["sensed_true_angle_deg"] = r1(sensed->angle_deg);
        const BallTouch& touch = behaviour.sensed_touch();
        nlohmann::json parts = nlohmann::json::array();
        if (touch.torso) parts.push_back("chest");
        if (touch.chin) parts.push_back("chin");
        if (touch.head) parts.push_back("head");
        if (touch.leg) parts.push_back("leg");
        o.detail["sensed_ball_touches"] = parts;
      }
    }
    if (on_trial) on_trial(k, o);
    out.push_back(std::move(o));
  }
  if (task_.tracing()) task_.traces().put(seed.value(), std::move(trace));
  return out;
}

}  // namespace laylearn
