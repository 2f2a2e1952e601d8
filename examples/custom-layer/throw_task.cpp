#include "throw_task.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include "core/config_node.hpp"
#include "core/policy_file.hpp"
#include "tasks/benchmark_tasks.hpp"  // BenchmarkTask: a Task whose trials are draws from a stream
#include "tasks/task_registry.hpp"

namespace example {
namespace {

using laylearn::ConfigNode;
using laylearn::ParameterSpace;
using laylearn::Policy;

constexpr double kGravity = 9.81;  // m/s^2

class ThrowAtTarget final : public laylearn::BenchmarkTask {
 public:
  ThrowAtTarget(ParameterSpace space, double target_m, double angle_sd_deg, double speed_sd,
                double base_angle, double base_speed)
      : BenchmarkTask(std::move(space), laylearn::BenchmarkTiming{}),
        angle_(*space_.index_of("angle")),
        speed_(*space_.index_of("speed")),
        target_m_(target_m),
        angle_sd_deg_(angle_sd_deg),
        speed_sd_(speed_sd),
        base_angle_(base_angle),
        base_speed_(base_speed) {}

  std::string name() const override { return "throw_at_target"; }
  std::string score_unit() const override { return "minus the miss distance (m)"; }

  // One throw: the release is the policy (plus the lower layer's throw) with Gaussian noise;
  // on flat ground the ball lands v^2 sin(2 theta) / g away.
  laylearn::TrialOutcome draw(const Policy& policy, laylearn::Rng& rng) const override {
    const double angle_deg = base_angle_ + policy[angle_] + rng.normal(0, angle_sd_deg_);
    const double speed = std::max(0.0, base_speed_ + policy[speed_] + rng.normal(0, speed_sd_));
    const double theta = angle_deg * std::numbers::pi / 180;
    const double landed_m = speed * speed * std::sin(2 * theta) / kGravity;
    laylearn::TrialOutcome out;
    out.value = -std::abs(landed_m - target_m_);
    out.robot_seconds = 2 * speed * std::sin(theta) / kGravity;  // the flight time
    out.detail = {{"landed_m", landed_m}};
    return out;
  }

 private:
  Eigen::Index angle_, speed_;
  double target_m_, angle_sd_deg_, speed_sd_, base_angle_, base_speed_;
};

// The registry's factory: reads the task node's settings, each bad one an InputError naming the
// file, key and line (ConfigNode does that).
std::unique_ptr<laylearn::Task> make_throw(const ConfigNode& node, const ParameterSpace& space,
                                           const std::filesystem::path& config_dir) {
  node.check_keys({"name", "target_m", "angle_sd_deg", "speed_sd", "lower"});
  if (!space.index_of("angle") || !space.index_of("speed") || space.size() != 2) {
    node.fail("a space of two parameters, angle (deg) and speed (m/s)", "another space");
  }
  const double target = node.get_double("target_m", 5);
  if (!(target > 0)) node.at("target_m").fail("a distance > 0");
  const double angle_sd = node.get_double("angle_sd_deg", 1);
  const double speed_sd = node.get_double("speed_sd", 0.1);
  if (!(angle_sd >= 0)) node.at("angle_sd_deg").fail("a number >= 0");
  if (!(speed_sd >= 0)) node.at("speed_sd").fail("a number >= 0");
  double base_angle = 0, base_speed = 0;
  if (auto lower = node.get("lower")) {
    // The lower layer's frozen throw: a policy file (its result.yaml) or the policy inline.
    const laylearn::PolicySetting throw_below = laylearn::read_policy_setting(*lower, config_dir);
    base_angle = throw_below.policy.at("angle").as_double();
    base_speed = throw_below.policy.at("speed").as_double();
  }
  return std::make_unique<ThrowAtTarget>(space, target, angle_sd, speed_sd, base_angle,
                                         base_speed);
}

}  // namespace

void register_throw_task() {
  laylearn::register_task("throw_at_target", &make_throw,
                          {{"lower", "the lower layer's throw, which this layer's policy corrects"}});
}

}  // namespace example
