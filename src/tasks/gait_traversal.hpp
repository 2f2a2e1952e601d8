// Layer 1's trial (Kohl & Stone): the robot walks back and forth between a pair of landmarks on
// the field, steering toward the far one by its own (noisy) localisation, and times itself over
// a fixed distance after a run-up; at the end it turns around for the next lap. A policy's score
// is its mean measured speed (mm/s) over its traversals. docs/gait-traversal.md.
#pragma once

#include <filesystem>
#include <memory>

#include "core/config_node.hpp"
#include "core/task.hpp"
#include "robot/body_trace.hpp"
#include "robot/model.hpp"
#include "robot/perception_config.hpp"
#include "tasks/trace_store.hpp"

namespace laylearn {

struct TraversalSettings {
  double lane_x_mm = 0;            // the landmarks' x: the pink/green beacons on the halfway line
  double landmark_y_mm = 1700;     // the landmarks stand at y = +-landmark_y_mm
  double timed_half_mm = 800;      // timed from y = -800 to +800 (or back): 1.6 m
  double turnaround_mm = 1100;     // turn around once past +-1100 mm (walls at +-1450 mm)
  double time_limit_s = 25;        // a traversal not finished by then ends
  double steer_gain_deg = 20;      // heading error giving a full turn command
  double turn_in_place_deg = 45;   // a larger heading error turns in place first
  double start_noise_mm = 40;      // the first start's position and heading spread
  double start_noise_deg = 5;
  double filter_tau_s = 0.3;       // the localisation filter's time constant
  std::string scene;               // MJCF scene; default: models/scene.xml
  LocalisationNoise localisation;  // from the perception config
  CameraSpec camera;               // from the perception config: only a full-body trace uses it
};

TraversalSettings read_traversal_settings(const ConfigNode& node, const std::filesystem::path& config_dir);

class GaitTraversalTask final : public Task {
 public:
  GaitTraversalTask(ParameterSpace space, TraversalSettings settings);
  std::string name() const override { return "gait_traversal"; }
  const ParameterSpace& space() const override { return space_; }
  std::string score_unit() const override { return "mm/s"; }
  // Task::summarise's fields, then "gait_traversal": {"speeds_mm_s" (in trial order), "falls"}.
  nlohmann::ordered_json summarise(std::span<const TrialOutcome> trials) const override;
  std::unique_ptr<Worker> make_worker() const override;
  const TraversalSettings& settings() const { return settings_; }
  // With tracing on, every evaluation leaves its JSONL trace in traces() (docs/report.md,
  // "Traces": a line per camera frame, or per servo frame with full-body tracing at that rate).
  void set_tracing(bool on, BodyTraceRate bodies = BodyTraceRate::off) {
    tracing_ = on;
    body_trace_ = on ? bodies : BodyTraceRate::off;
  }
  bool tracing() const { return tracing_; }
  BodyTraceRate body_trace() const { return body_trace_; }
  TraceStore& traces() const { return *traces_; }

 private:
  ParameterSpace space_;
  TraversalSettings settings_;
  std::shared_ptr<const RobotModel> model_;
  bool tracing_ = false;
  BodyTraceRate body_trace_ = BodyTraceRate::off;
  std::shared_ptr<TraceStore> traces_ = std::make_shared<TraceStore>();
};

std::unique_ptr<Task> make_gait_traversal(const ConfigNode& node, const ParameterSpace& space,
                                          const std::filesystem::path& config_dir);

}  // namespace laylearn
