// The ball-acquisition task (Fidelman & Stone, Fig. 4; docs/acquisition.md): 12 trials per
// policy on the simulated ERS-7 in the walled field, each a Fig. 4 trial (locate the ball,
// approach, capture, sense, kick, turn 180); score = captures / trials.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "core/task.hpp"
#include "robot/gait_params.hpp"
#include "robot/model.hpp"
#include "robot/body_trace.hpp"
#include "robot/perception_config.hpp"
#include "tasks/acquisition_behaviour.hpp"
#include "tasks/trace_store.hpp"

namespace laylearn {

std::string acquisition_space_path();       // configs/acquisition-space.yaml
std::string initial_acquisition_path();     // configs/acquisition-initial.yaml
const ParameterSpace& acquisition_space();  // read once; InputError if the file is bad

enum class AcquisitionMode {
  continuous,  // placed at random once per evaluation; each trial starts where the last ended
  reset,       // placed at random before every trial
};

// What a trial's value is: the robot's own verdict, the paper's (the tilt sensor reports a
// capture), or, for simulation studies of what that rule costs, a capture whose ball was under
// the chin when the tilt was read (ground truth no robot has; docs/acquisition.md).
enum class AcquisitionReward { sensor, under_chin };

struct BallAcquisitionSettings {
  GaitParams gait;  // the frozen lower layer, from a gait file or written inline
  AcquisitionMode mode = AcquisitionMode::continuous;
  AcquisitionReward reward = AcquisitionReward::sensor;
  // A trial that has not reached a capture attempt after this much robot time is a failure.
  double time_limit_s = 60;
  // A trial starts "near a wall" when the ball's centre is closer than this to a wall face.
  double near_wall_mm = 200;
  // Random placement: the robot's body-frame origin at least this far from every wall face, the
  // ball's centre at least ball_wall_clearance_mm from one, and the two at least
  // min_separation_mm apart.
  double robot_wall_clearance_mm = 250;
  double ball_wall_clearance_mm = 50;
  double min_separation_mm = 400;
  PerceptionConfig perception;
  BehaviourSettings behaviour;
  std::string scene;  // default: models/scene.xml
};

// Trace lines (docs/acquisition.md) per evaluation, keyed by the evaluation's seed, filled by the
// workers when tracing is on.
using AcquisitionTraceStore = TraceStore;

class BallAcquisition final : public Task {
 public:
  BallAcquisition(ParameterSpace space, BallAcquisitionSettings settings);
  std::string name() const override { return "ball_acquisition"; }
  const ParameterSpace& space() const override { return space_; }
  std::string score_unit() const override { return "success rate"; }
  std::optional<ValueRange> trial_value_range() const override { return ValueRange{0, 1}; }
  // Task::summarise's fields, then "ball_acquisition": AcquisitionSummary's JSON.
  nlohmann::ordered_json summarise(std::span<const TrialOutcome> trials) const override;
  std::unique_ptr<Worker> make_worker() const override;

  const BallAcquisitionSettings& settings() const { return settings_; }
  const std::shared_ptr<const RobotModel>& model() const { return model_; }
  // With tracing on, every evaluation leaves its JSONL trace in traces().
  void set_tracing(bool on) { tracing_ = on; }
  bool tracing() const { return tracing_; }
  // With tracing on, whether its lines carry every body's pose (docs/report.md, "Full-body
  // traces"): off (the trace as before), at each camera frame, or at every servo frame.
  void set_body_trace(BodyTraceRate rate) { body_trace_ = rate; }
  BodyTraceRate body_trace() const { return tracing_ ? body_trace_ : BodyTraceRate::off; }
  AcquisitionTraceStore& traces() const { return *traces_; }

 private:
  ParameterSpace space_;
  BallAcquisitionSettings settings_;
  std::shared_ptr<const RobotModel> model_;
  bool tracing_ = false;
  BodyTraceRate body_trace_ = BodyTraceRate::off;
  std::shared_ptr<AcquisitionTraceStore> traces_;
};

// The task node's settings: gait (required: a gait file, relative to config_dir or absolute, or
// the gait inline as {parameter: value}), mode, time_limit_s, near_wall_mm, perception (a
// perception config file, relative to config_dir), capture (the capture motion's settings).
// Unknown keys, bad values, a missing or bad gait or perception file are InputErrors.
BallAcquisitionSettings read_ball_acquisition_settings(const ConfigNode& node,
                                                       const std::filesystem::path& config_dir);
// The capture motion's settings (task.capture): every key optional, the defaults those of
// CaptureSettings; values out of range are InputErrors naming the key.
CaptureSettings read_capture_settings(const ConfigNode& node);
std::unique_ptr<Task> make_ball_acquisition(const ConfigNode& node, const ParameterSpace& space,
                                            const std::filesystem::path& config_dir);

}  // namespace laylearn
