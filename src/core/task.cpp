#include "core/task.hpp"

namespace laylearn {

nlohmann::json TrialOutcome::to_json() const {
  nlohmann::json j = {{"value", value}, {"robot_seconds", robot_seconds}};
  if (!detail.empty()) j["detail"] = detail;
  return j;
}

TrialOutcome TrialOutcome::from_json(const nlohmann::json& j) {
  TrialOutcome t;
  t.value = j.at("value").get<double>();
  t.robot_seconds = j.at("robot_seconds").get<double>();
  if (j.contains("detail")) t.detail = j.at("detail");
  return t;
}

double Task::aggregate(std::span<const TrialOutcome> trials) const {
  if (trials.empty()) return 0.0;
  double sum = 0;
  for (const auto& t : trials) sum += t.value;
  return sum / static_cast<double>(trials.size());
}

}  // namespace laylearn
