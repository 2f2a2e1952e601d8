// Walking a gait for a while and measuring what it does: the `gait walk` command and the gait
// tests share this.
#pragma once

#include <cstdint>
#include <memory>

#include "robot/gait_params.hpp"
#include "robot/model.hpp"

namespace laylearn {

struct WalkMeasurement {
  double speed_mm_s = 0;          // forward speed along the starting heading, after the warm-up
  bool fell = false;
  double lateral_drift_mm = 0;    // sideways displacement at the end, relative to the start heading
  double heading_change_deg = 0;  // total turn, unwrapped (+ left)
  double seconds = 0;             // simulated
  std::uint64_t clamped_targets = 0;
  int warnings = 0;
};

struct WalkRequest {
  double seconds = 10;
  WalkCommand command{1.0, 0.0, 0.0};
  std::uint64_t seed = 0;       // perturbs the start (heading up to +-5 deg, legs +-1 deg)
  double warm_up_s = 1.0;       // speed is measured from here to the end
};

// Walks on the model's floor from the origin (the flat scene by default: nothing in the way).
WalkMeasurement measure_walk(std::shared_ptr<const RobotModel> model, const GaitParams& gait,
                             const WalkRequest& request);

}  // namespace laylearn
