// What a set of ball-acquisition trials came to: captures (with a Wilson 95% interval), near a
// wall and in the open field, capture attempts, time-outs, falls, balls under the robot, and the
// captures whose ball was under the chin when the tilt was read (as against a head resting on a
// ball further out: ground truth the robot does not have, docs/acquisition.md). One
// summary for every command that measures acquisition (acquisition evaluate, reproduce).
#pragma once

#include <nlohmann/json.hpp>

#include <span>

#include "core/task.hpp"

namespace laylearn {

// A capture's ball is under the chin if, when the tilt is read, its centre lies no more than
// this far from the neck base (sensed_true_distance_mm): the jaw's tip at the tilt's -75 deg is
// about 74 mm out, and the measured captures fall in two groups, 47-76 mm (the chin trap) and
// 117-144 mm (a head resting on the ball's top; docs/results/acquisition.md). A choice in the gap.
inline constexpr double kUnderChinMaxDistanceMm = 100;
inline bool ball_under_chin(double sensed_true_distance_mm) {
  return sensed_true_distance_mm <= kUnderChinMaxDistanceMm;
}

struct AcquisitionSummary {
  long trials = 0, successes = 0;
  long near_wall_trials = 0, near_wall_successes = 0;
  long attempts = 0, timeouts = 0, falls = 0, ball_under_robot = 0;
  long captures_under_chin = 0;
  long unstable = 0;  // trials ended by a MuJoCo warning (AcquisitionWorker)
  double robot_seconds = 0;

  void add(const TrialOutcome& t);
  static AcquisitionSummary of(std::span<const TrialOutcome> trials);

  double success_rate() const;
  // {"trials", "successes", "success_rate", "ci95", "near_wall": {"trials", "successes"},
  //  "open_field": {...}, "attempts", "timeouts", "falls", "ball_under_robot",
  //  "captures_under_chin", "robot_seconds"}, and "unstable" (after captures_under_chin) only
  //  when a trial was ended by a MuJoCo warning, so that reports from before it read the same.
  nlohmann::ordered_json to_json() const;
};

}  // namespace laylearn
