#include "tasks/acquisition_summary.hpp"

#include "core/stats.hpp"
#include "core/task.hpp"

namespace laylearn {

namespace {

// A capture under the chin: the record's flag, or for records written before it (with
// sensed_true_distance_mm) the same rule applied to the distance.
bool under_chin(const TrialOutcome& t) {
  if (const auto flag = t.detail.find("captured_under_chin"); flag != t.detail.end())
    return flag->is_boolean() && flag->get<bool>();
  const auto it = t.detail.find("sensed_true_distance_mm");
  return it != t.detail.end() && it->is_number() && ball_under_chin(it->get<double>());
}

}  // namespace

void AcquisitionSummary::add(const TrialOutcome& t) {
  const bool ok = trial_succeeded(t);
  ++trials;
  successes += ok;
  if (t.detail.value("near_wall", false)) {
    ++near_wall_trials;
    near_wall_successes += ok;
  }
  attempts += t.detail.value("attempted", false);
  timeouts += t.detail.value("timed_out", false);
  falls += t.detail.value("fell", false);
  ball_under_robot += t.detail.value("ball_under_robot", false);
  unstable += t.detail.value("unstable", false);
  if (ok) captures_under_chin += under_chin(t);
  robot_seconds += t.robot_seconds;
}

AcquisitionSummary AcquisitionSummary::of(std::span<const TrialOutcome> trials) {
  AcquisitionSummary s;
  for (const TrialOutcome& t : trials) s.add(t);
  return s;
}

double AcquisitionSummary::success_rate() const {
  return trials > 0 ? static_cast<double>(successes) / static_cast<double>(trials) : 0.0;
}

nlohmann::ordered_json AcquisitionSummary::to_json() const {
  nlohmann::ordered_json j;
  j["trials"] = trials;
  j["successes"] = successes;
  j["success_rate"] = success_rate();
  const auto [lo, hi] = wilson_interval(successes, trials);
  j["ci95"] = {lo, hi};
  j["near_wall"] = {{"trials", near_wall_trials}, {"successes", near_wall_successes}};
  j["open_field"] = {{"trials", trials - near_wall_trials},
                     {"successes", successes - near_wall_successes}};
  j["attempts"] = attempts;
  j["timeouts"] = timeouts;
  j["falls"] = falls;
  j["ball_under_robot"] = ball_under_robot;
  j["captures_under_chin"] = captures_under_chin;
  if (unstable > 0) j["unstable"] = unstable;
  j["robot_seconds"] = robot_seconds;
  return j;
}

}  // namespace laylearn
