#include "core/task.hpp"

#include <vector>

#include "core/stats.hpp"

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

nlohmann::ordered_json Task::summarise(std::span<const TrialOutcome> trials) const {
  std::vector<double> values;
  double robot_seconds = 0;
  for (const TrialOutcome& t : trials) {
    values.push_back(t.value);
    robot_seconds += t.robot_seconds;
  }
  nlohmann::ordered_json j;
  j["trials"] = trials.size();
  j["score"] = aggregate(trials);
  j["score_unit"] = score_unit();
  j["mean_value"] =
      values.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(mean_of(values));
  j["ci95"] = nullptr;
  if (const auto ci = interval95(values, all_binary(values)); ci && values.size() >= 2)
    j["ci95"] = {{"lo", ci->lo}, {"hi", ci->hi}, {"method", ci->method}};
  j["robot_seconds"] = robot_seconds;
  return j;
}

}  // namespace laylearn
