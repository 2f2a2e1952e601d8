#include "tasks/shifted_quadratic.hpp"

#include "core/format.hpp"
#include "core/policy_file.hpp"

namespace laylearn {

ShiftedQuadratic::ShiftedQuadratic(ParameterSpace space, Policy optimum, Eigen::VectorXd scale,
                                   double noise_sd, BenchmarkTiming timing, double penalty)
    : BenchmarkTask(space, timing),
      inner_(std::move(space), std::move(optimum), std::move(scale), noise_sd, timing),
      penalty_(penalty) {}

TrialOutcome ShiftedQuadratic::draw(const Policy& policy, Rng& rng) const {
  TrialOutcome t = inner_.draw(policy, rng);
  t.value -= penalty_;
  return t;
}

std::unique_ptr<Task> make_shifted_quadratic(const ConfigNode& node, const ParameterSpace& space,
                                             const std::filesystem::path& config_dir) {
  node.check_keys({"name", "lower", "offset", "shift", "prefer", "scale", "noise_sd",
                   "seconds_per_trial", "trial_wall_ms"});
  // The offsets need not lie inside the bounds (only the shifted optimum is meaningful), so they
  // are read as plain numbers rather than as a policy.
  Policy optimum = Policy::Zero(static_cast<Eigen::Index>(space.size()));
  if (auto offset = node.get("offset")) {
    offset->check_keys(space.names());
    for (std::size_t i = 0; i < space.size(); ++i) {
      optimum[static_cast<Eigen::Index>(i)] = offset->get_double(space[i].name, 0.0);
    }
  }
  const ConfigNode shift = node.at("shift");
  shift.expect_map();
  shift.check_keys(space.names());
  if (shift.keys().empty()) shift.fail("a map {parameter: lower-layer parameter}", "an empty map");
  // A policy file or the lower policy inline (core/policy_file.hpp).
  const PolicySetting lower = read_policy_setting(node.at("lower"), config_dir);
  const ConfigNode& lower_policy = lower.policy;
  const std::string lower_source = lower.file.empty() ? "inline" : "in " + lower.file;
  for (const std::string& key : shift.keys()) {
    const std::string from = shift.at(key).as_string();
    const auto value = lower_policy.get(from);
    if (!value) {
      shift.at(key).fail("a parameter of the lower policy {" + join(lower_policy.keys(), ", ") +
                         "} (" + lower_source + ")");
    }
    optimum[static_cast<Eigen::Index>(*space.index_of(key))] += value->as_double();
  }
  double penalty = 0;
  if (auto prefer = node.get("prefer")) {
    prefer->expect_map();
    for (const std::string& key : prefer->keys()) {
      const auto value = lower_policy.get(key);
      if (!value) {
        prefer->at(key).fail("a target for a parameter of the lower policy {" +
                             join(lower_policy.keys(), ", ") + "} (" + lower_source + ")");
      }
      const double d = value->as_double() - prefer->at(key).as_double();
      penalty += d * d;
    }
  }
  Eigen::VectorXd scale = per_dimension(space, node, "scale", 1.0);
  const double noise_sd = node.get_double("noise_sd", 0.0);
  if (!(noise_sd >= 0 && noise_sd <= 1e100)) node.at("noise_sd").fail("a number from 0 to 1e100");
  return std::make_unique<ShiftedQuadratic>(space, optimum, scale, noise_sd,
                                            read_benchmark_timing(node), penalty);
}

}  // namespace laylearn
